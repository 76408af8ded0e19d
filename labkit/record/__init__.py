"""Everything that reads or writes study data: MCAP, the study database, recovery, audit."""

__all__: list[str] = []
