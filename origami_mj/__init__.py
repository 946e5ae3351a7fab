"""origami_mj: origami and compliant multistable mechanisms as MuJoCo simulations."""

__version__ = "0.1.0"
