"""Importers of other studies' data into labkit study folders.

Each importer writes through labkit's own parts: the protocol loader validates the study's
protocol, :class:`~labkit.record.recorder.TrialRecorder` writes one MCAP file per trial on
labkit's channels, and the :class:`~labkit.record.ledger.Ledger` records participants, trials and
metrics, so an imported study is read, exported and analysed like a recorded one.
"""

from labkit.record.importers.mullen2021 import (
    ImportReport,
    UnsafePickleError,
    import_mullen2021,
    load_pickle,
)

__all__ = ["ImportReport", "UnsafePickleError", "import_mullen2021", "load_pickle"]
