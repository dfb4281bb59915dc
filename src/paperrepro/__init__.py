"""paperrepro: re-derive, re-simulate and re-check a published robotics paper."""

__version__ = "0.1.0"
