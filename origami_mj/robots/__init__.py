"""Robots in MuJoCo built from origami and multistable mechanisms (Chapters 3-5)."""
