"""Packaged experiment configs (installed as ``jaxconn.configs``).

Each file defines ``get_config(arg: str | None = None) -> ml_collections.ConfigDict``; the
argument selects a variant, e.g. ``dual_fixed.py:quick``.
"""
