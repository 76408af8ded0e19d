"""Alembic's environment: migrate the connection labkit hands over (or ``sqlalchemy.url``).

labkit runs the migrations itself (:func:`labkit.record.database.upgrade`); this file also lets a
developer run ``alembic`` with a config whose ``script_location`` points here.
"""

from __future__ import annotations

from alembic import context
from sqlalchemy import engine_from_config, pool

from labkit.record.models import Base


def _run_on(connection: object) -> None:
    # render_as_batch: SQLite can only alter tables by copying them.
    context.configure(connection=connection, target_metadata=Base.metadata, render_as_batch=True)
    with context.begin_transaction():
        context.run_migrations()


def _run() -> None:
    config = context.config
    connection = config.attributes.get("connection")
    if connection is not None:
        _run_on(connection)
        return
    engine = engine_from_config(
        config.get_section(config.config_ini_section) or {},
        prefix="sqlalchemy.",
        poolclass=pool.NullPool,
    )
    with engine.begin() as conn:
        _run_on(conn)


# Imported outside Alembic (pytest --doctest-modules imports every module): nothing to run.
if hasattr(context, "config"):
    _run()
