"""The shared-autonomy mathematics of Mullen et al. (2021), §IV: pure, vectorised numpy."""

__all__: list[str] = []
