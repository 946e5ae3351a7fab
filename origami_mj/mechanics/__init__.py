"""Quasi-static mechanics (numpy/scipy, no MuJoCo)."""
