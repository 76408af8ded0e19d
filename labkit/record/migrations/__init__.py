"""Alembic migrations of the study database (run by :func:`labkit.record.database.upgrade`)."""
