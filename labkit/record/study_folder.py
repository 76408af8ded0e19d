"""The study folder: its layout, its settings file, and creating or opening its ledger.

A study is one folder::

    study.json      which database holds the ledger (default: study.db beside it)
    study.db        SQLite in WAL mode (or any SQLAlchemy URL given at creation)
    recordings/     one MCAP file per trial
    exports/        tidy tables written by the analysis
    reports/        reports written by the analysis
    locks/          one session lock per participant (made by the first session;
                    labkit.record.session_lock)

:func:`create_study` makes one whole or not at all (it is built beside the target and renamed
into place); :func:`open_study` refuses a folder whose settings or database are damaged or
missing with what to do about it, and never replaces a lost ledger with an empty one. Both
return the :class:`~labkit.record.ledger.Ledger`; the database underneath is
:mod:`labkit.record.database`.

Examples
--------
>>> import tempfile, pathlib
>>> from labkit.protocol.model import bundled_protocol
>>> folder = pathlib.Path(tempfile.mkdtemp()) / "study"
>>> create_study(folder, bundled_protocol("demo-quick")).close()
>>> sorted(p.name for p in folder.iterdir())
['exports', 'recordings', 'reports', 'study.db', 'study.json']
>>> with open_study(folder, read_only=True) as ledger:
...     ledger.study().name
'study'
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import time
from pathlib import Path
from typing import TypedDict

from sqlalchemy import make_url, select
from sqlalchemy.exc import IntegrityError, SQLAlchemyError
from sqlalchemy.orm import sessionmaker

import labkit
from labkit.errors import RecordError, StudyError
from labkit.protocol.model import load_protocol
from labkit.record.atomic import fsync_folder, write_atomic
from labkit.record.database import make_engine, require_current_schema, upgrade
from labkit.record.init_lock import creating_study
from labkit.record.ledger import Ledger, LedgerError
from labkit.record.models import Protocol, Study
from labkit.record.paths import STUDY_FILE

__all__ = ["DB_FILE", "FOLDERS", "STUDY_FILE", "create_study", "open_study"]

DB_FILE = "study.db"
#: The study folder's sub-folders.
FOLDERS = ("recordings", "exports", "reports")


def _protocol_text_and_hash(protocol_path: Path) -> tuple[str, str, str]:
    """(text, sha256 of the file's bytes, name), validated by the protocol loader."""
    protocol = load_protocol(protocol_path)
    return protocol.text, protocol.sha256, protocol.id


def create_study(
    folder: str | os.PathLike[str],
    protocol_path: str | os.PathLike[str],
    *,
    db_url: str | None = None,
    name: str | None = None,
    synchronous: str = "NORMAL",
    exist_ok: bool = False,
) -> Ledger:
    """Create a study folder: its layout, the database schema (by migration), the protocol.

    Parameters
    ----------
    folder : path-like
        A new or empty folder.
    protocol_path : path-like
        The protocol YAML; its exact text and sha256 are stored.
    db_url : str, optional
        SQLAlchemy URL of the database; default SQLite ``study.db`` in the folder.
    name : str, optional
        The study's name; default the folder's name.
    exist_ok : bool
        When ``folder`` already holds a study of this same protocol, name and database, open
        it instead of failing (so the command that was interrupted after the study was made
        completes when run again); the returned ledger's ``existed`` is then true.
    """
    folder = Path(folder)
    text, sha256, protocol_name = _protocol_text_and_hash(Path(protocol_path))
    db_url = _check_db_url(db_url)
    study_name = name or folder.resolve().name
    if exist_ok and (folder / STUDY_FILE).is_file():
        return _existing_study(folder, sha256, study_name, db_url)
    _check_new_folder(folder)
    try:
        folder.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise StudyError(f"cannot create {folder.parent}: {error.strerror or error}") from None
    # One init of this folder at a time: a second one at once is refused (it would clear the
    # first's half-made folder below). The checks are made again under the lock, since the
    # first may have finished in the meantime.
    with creating_study(folder):
        if exist_ok and (folder / STUDY_FILE).is_file():
            return _existing_study(folder, sha256, study_name, db_url)
        _check_new_folder(folder)
        study_id = _build_and_rename(
            folder, text, sha256, protocol_name, db_url, study_name, synchronous
        )
    url = db_url or f"sqlite:///{(folder / DB_FILE).resolve()}"
    return Ledger(make_engine(url, synchronous=synchronous), folder=folder, study_id=study_id)


def _build_and_rename(
    folder: Path,
    text: str,
    sha256: str,
    protocol_name: str,
    db_url: str | None,
    study_name: str,
    synchronous: str,
) -> int:
    """Build the study beside ``folder`` and rename it into place; the study's id."""
    # Built in a hidden folder beside the target and renamed into place only when complete,
    # so a kill at any point leaves either no study or a whole one (never a study.db without
    # its study.json); a rerun of the same command clears what a killed one left.
    for stale in folder.parent.glob(f".{folder.name}.init-*"):
        shutil.rmtree(stale, ignore_errors=True)
    staging = folder.parent / f".{folder.name}.init-{secrets.token_hex(4)}"
    staging.mkdir()
    try:
        study_id = _lay_out(staging, text, sha256, protocol_name, db_url, study_name, synchronous)
        fsync_folder(staging)
        os.replace(staging, folder)  # atomic; the target is absent or an empty folder
        fsync_folder(folder.parent)
    except BaseException as error:
        shutil.rmtree(staging, ignore_errors=True)
        if isinstance(error, OSError):
            raise RecordError(
                f"cannot create the study in {folder}: {error.strerror or error}"
            ) from None
        raise
    return study_id


def _existing_study(folder: Path, sha256: str, name: str, db_url: str | None) -> Ledger:
    ledger = open_study(folder)
    same = (
        ledger.protocol().sha256 == sha256
        and ledger.study().name == name
        and _read_settings(folder)["db_url"] == db_url
    )
    if not same:
        ledger.close()
        raise StudyError(
            f"{folder} already holds another study (another protocol, name or "
            f"database); a study is created in a new or empty folder"
        )
    ledger.existed = True
    return ledger


def _check_new_folder(folder: Path) -> None:
    if folder.is_file() or (folder.exists() and not folder.is_dir()):
        raise StudyError(
            f"{folder} is a file, not a folder; a study is created in a new or "
            f"empty folder: pick another path"
        )
    if folder.is_dir() and any(folder.iterdir()):
        raise StudyError(f"{folder} is not empty; a study is created in a new or empty folder")


def _check_db_url(db_url: str | None) -> str | None:
    """Refuse a database that would not outlive the command or would move with the cwd."""
    if db_url is None:
        return None
    try:
        url = make_url(db_url)
    except (SQLAlchemyError, ValueError) as error:
        raise StudyError(
            f"--db {db_url!r} is not a database URL ({error}); e.g. "
            f"postgresql+psycopg://user@host/db, or leave --db out for SQLite "
            f"study.db in the folder"
        ) from None
    if url.get_backend_name() == "sqlite":
        database = url.database or ""
        if (
            database in ("", ":memory:")
            or database.startswith("file::memory:")
            or url.query.get("mode") == "memory"
        ):
            raise StudyError(
                f"--db {db_url!r} is an in-memory SQLite database, which is gone "
                f"when the command ends; leave --db out (study.db in the folder) "
                f"or give an absolute path, sqlite:////abs/path/study.db"
            )
        if not Path(database).is_absolute():
            raise StudyError(
                f"--db {db_url!r} is a relative SQLite path, which would be "
                f"resolved against whatever folder a later command runs in; give "
                f"an absolute path (sqlite:////abs/path/study.db) or leave --db "
                f"out for study.db in the study folder"
            )
    return db_url


def _lay_out(
    folder: Path,
    text: str,
    sha256: str,
    protocol_name: str,
    db_url: str | None,
    study_name: str,
    synchronous: str,
) -> int:
    for sub in FOLDERS:
        (folder / sub).mkdir()
    url = db_url or f"sqlite:///{(folder / DB_FILE).resolve()}"
    engine = make_engine(url, synchronous=synchronous)
    upgrade(engine)
    factory = sessionmaker(engine, expire_on_commit=False)
    try:
        with factory.begin() as db:
            protocol = db.scalar(select(Protocol).where(Protocol.sha256 == sha256))
            if protocol is None:
                protocol = Protocol(
                    sha256=sha256, name=protocol_name, content=text, created_utc_ns=time.time_ns()
                )
                db.add(protocol)
                db.flush()
            study = Study(
                name=study_name,
                protocol_id=protocol.id,
                created_utc_ns=time.time_ns(),
                labkit_version=labkit.__version__,
            )
            db.add(study)
            db.flush()
            study_id = study.id
    except IntegrityError as error:
        raise LedgerError(
            f"the database already holds a study named {study_name!r}; pass another name"
        ) from error
    finally:
        engine.dispose()  # SQLite checkpoints its WAL into study.db on the last close
    settings = {"format": 1, "study": study_name, "study_id": study_id, "db_url": db_url}
    write_atomic(folder / STUDY_FILE, (json.dumps(settings, indent=2) + "\n").encode())
    return study_id


def open_study(
    folder: str | os.PathLike[str], *, synchronous: str = "NORMAL", read_only: bool = False
) -> Ledger:
    """Open the ledger of an existing study folder.

    Parameters
    ----------
    folder : path-like
        The study folder.
    synchronous : str
        SQLite's ``synchronous`` setting for this connection.
    read_only : bool
        For commands that only read (``audit``, ``session status``): the schema is not
        upgraded (an older study is refused with how to upgrade it), so the command changes
        nothing.

    Raises
    ------
    StudyError
        When the folder is not a study, its ``study.json`` is damaged, or its database is
        missing or empty (a lost ledger is never silently replaced by a new empty one).
    """
    folder = Path(folder)
    settings = _read_settings(folder)
    url = settings["db_url"] or f"sqlite:///{(folder / DB_FILE).resolve()}"
    if settings["db_url"] is None:
        _require_ledger_file(folder / DB_FILE)
    else:
        _check_db_url(settings["db_url"])
    engine = make_engine(url, synchronous=synchronous)
    if read_only:
        require_current_schema(engine, folder)
    else:
        upgrade(engine)
    ledger = Ledger(engine, folder=folder, study_id=settings["study_id"])
    try:
        ledger.study()
    except (LedgerError, SQLAlchemyError) as error:
        ledger.close()
        raise StudyError(
            f"{folder}/{STUDY_FILE} names study {settings['study_id']}, which its "
            f"database does not hold ({error}); is study.json from another "
            f"study?"
        ) from None
    return ledger


class _Settings(TypedDict):
    """What the ledger is opened with from ``study.json``: the study's id in its database and
    the database's URL (``None``: the folder's own SQLite file)."""

    study_id: int
    db_url: str | None


def _read_settings(folder: Path) -> _Settings:
    """``study.json``, checked: a clear error for every way it can be missing or damaged."""
    path = folder / STUDY_FILE
    if not folder.is_dir():
        what = "does not exist" if not folder.exists() else "is a file"
        raise StudyError(
            f"{folder} is not a study folder ({what}); give the folder that "
            f"`labkit study init` made"
        )
    if not path.is_file():
        raise StudyError(
            f"{folder} is not a study folder (no {STUDY_FILE}); create one with "
            f"`labkit study init {folder} --protocol FILE`"
        )
    fix = (
        f"restore {path} from a backup, or rewrite it as "
        f'{{"format": 1, "study": NAME, "study_id": 1, "db_url": null}}'
    )
    try:
        settings = json.loads(path.read_bytes().decode("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as error:
        raise StudyError(f"{path} is damaged (not JSON: {error}); {fix}") from None
    if not isinstance(settings, dict):
        raise StudyError(
            f"{path} is damaged (a JSON {type(settings).__name__}, expected an object); {fix}"
        )
    study_id = settings.get("study_id")
    db_url = settings.get("db_url")
    if isinstance(study_id, bool) or not isinstance(study_id, int) or study_id < 1:
        raise StudyError(
            f"{path} is damaged (study_id is {study_id!r}, expected a positive integer); {fix}"
        )
    if db_url is not None and not isinstance(db_url, str):
        raise StudyError(f"{path} is damaged (db_url is {db_url!r}, expected a URL or null); {fix}")
    return {"study_id": study_id, "db_url": db_url or None}


def _require_ledger_file(path: Path) -> None:
    if not path.is_file():
        raise StudyError(
            f"{path} is missing: the study's ledger is gone. Restore it from a "
            f"backup; labkit never replaces a lost ledger with an empty one"
        )
    if path.stat().st_size == 0:
        raise StudyError(
            f"{path} is empty (0 bytes): the study's ledger is lost. Restore it "
            f"from a backup; labkit never replaces it with an empty one"
        )
