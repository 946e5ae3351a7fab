"""Gymnasium environments of origami_mj, importable as ``origami_mj.envs``.

The environments arrive with their scenes (see the project's issue tracker); importing
this package registers every environment that exists.
"""
