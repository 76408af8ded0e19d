"""The simulated participant: a model of a person teleoperating in the paper's setting."""

__all__: list[str] = []
