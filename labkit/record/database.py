"""The study database's connection and schema: a SQLAlchemy engine, and Alembic migrations.

SQLite is opened with ``journal_mode=WAL`` and ``synchronous=NORMAL`` by default (a committed
transaction survives a process crash; a power cut may lose the last ones); ``FULL`` also
survives a power cut, at a cost measured by ``labkit bench recorder``. Any other SQLAlchemy URL
(PostgreSQL in CI) is used as given.

The schema is made and changed only by the migrations in ``labkit/record/migrations/``:
:func:`upgrade` runs them (a study is upgraded whenever a command that writes opens it), and
:func:`require_current_schema` refuses, without changing anything, a database that is not at
this labkit's revision (for the commands that only read).

Both first read the database's revision with one query and compare it with
:data:`SCHEMA_HEAD`; Alembic (a fifth of a second of CPU to import) is loaded only when a
migration has to run, which for a study at this labkit's revision is never.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from sqlalchemy import Connection, Engine, create_engine, event, inspect, text
from sqlalchemy.engine.interfaces import DBAPIConnection
from sqlalchemy.exc import SQLAlchemyError
from sqlalchemy.pool import ConnectionPoolEntry

from labkit.errors import RecordError, StudyError

if TYPE_CHECKING:
    from alembic.config import Config

__all__ = ["MIGRATIONS", "SCHEMA_HEAD", "make_engine", "require_current_schema", "upgrade"]

#: The Alembic script folder.
MIGRATIONS = Path(__file__).parent / "migrations"
#: The revision of the newest migration in :data:`MIGRATIONS`, which a current study database
#: is at (tests/record/test_record_db.py checks it against Alembic's head: a new migration
#: must change it).
SCHEMA_HEAD = "0009"
#: Alembic's table of the revision a database is at (its default name).
_VERSION_TABLE = "alembic_version"
_SYNCHRONOUS = ("OFF", "NORMAL", "FULL", "EXTRA")


def make_engine(url: str, *, synchronous: str = "NORMAL") -> Engine:
    """A SQLAlchemy engine for ``url``; SQLite gets WAL, foreign keys and ``synchronous``."""
    synchronous = synchronous.upper()
    if synchronous not in _SYNCHRONOUS:
        raise RecordError(f"synchronous must be one of {_SYNCHRONOUS}; got {synchronous!r}")
    try:
        engine = create_engine(url)
    except (SQLAlchemyError, ImportError) as error:
        raise RecordError(f"cannot open database {url!r}: {error}") from error
    if engine.dialect.name == "sqlite":

        @event.listens_for(engine, "connect")
        def _pragmas(dbapi_connection: DBAPIConnection, _record: ConnectionPoolEntry) -> None:
            cursor = dbapi_connection.cursor()
            cursor.execute("PRAGMA journal_mode=WAL")
            cursor.execute(f"PRAGMA synchronous={synchronous}")
            cursor.execute("PRAGMA foreign_keys=ON")
            cursor.execute("PRAGMA busy_timeout=10000")
            cursor.close()

    return engine


def _config() -> Config:
    from alembic.config import Config

    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    return config


def _revisions(connection: Connection) -> set[str]:
    """The revisions the database is at: none before its first migration."""
    if not inspect(connection).has_table(_VERSION_TABLE):
        return set()
    return set(connection.scalars(text(f"SELECT version_num FROM {_VERSION_TABLE}")))


def upgrade(engine: Engine, revision: str = "head") -> None:
    """Run the Alembic migrations on ``engine`` up to ``revision`` (default: the latest).

    A database already at :data:`SCHEMA_HEAD` is left as it is without loading Alembic.
    """
    try:
        if revision == "head":
            with engine.connect() as connection:
                if _revisions(connection) == {SCHEMA_HEAD}:
                    return
        from alembic import command

        config = _config()
        with engine.begin() as connection:
            config.attributes["connection"] = connection
            command.upgrade(config, revision)
    except SQLAlchemyError as error:
        raise RecordError(
            f"cannot migrate the study database at {engine.url!r}: "
            f"{error.__class__.__name__}: {getattr(error, 'orig', error)}"
        ) from error


def require_current_schema(engine: Engine, folder: Path) -> None:
    """Refuse the database of the study ``folder`` unless it is at this labkit's revision.

    Raises
    ------
    StudyError
        When the database cannot be read, or its revision is older (or newer) than the
        migrations': the message says how to upgrade it.
    """
    heads = {SCHEMA_HEAD}
    try:
        with engine.connect() as connection:
            current = _revisions(connection)
    except SQLAlchemyError as error:
        raise StudyError(
            f"cannot read the study database of {folder}: {getattr(error, 'orig', error)}"
        ) from None
    if current != heads:
        raise StudyError(
            f"the study database of {folder} is at schema revision "
            f"{sorted(current) or 'none'}, this labkit's is {sorted(heads)}; this "
            f"command only reads, so run one that writes (e.g. `labkit note`) "
            f"to upgrade it first"
        )
