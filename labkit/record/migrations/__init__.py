"""Alembic migrations of the study database (run by :func:`labkit.record.db.upgrade`)."""
