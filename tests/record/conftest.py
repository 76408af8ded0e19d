"""Fixtures of the recording tests: a study database on every supported backend."""

from __future__ import annotations

import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest


@pytest.fixture(params=["sqlite", "postgresql"])
def db_url(request: pytest.FixtureRequest) -> Iterator[str | None]:
    """``None`` (the default SQLite ``study.db``) or a URL of a fresh PostgreSQL schema."""
    if request.param == "sqlite":
        yield None
        return
    from sqlalchemy import create_engine, text

    base = request.getfixturevalue("postgres_url")
    schema = f"labkit_{uuid.uuid4().hex[:12]}"
    engine = create_engine(base)
    with engine.begin() as connection:
        connection.execute(text(f"CREATE SCHEMA {schema}"))
    separator = "&" if "?" in base else "?"
    try:
        yield f"{base}{separator}options=-csearch_path%3D{schema}"
    finally:
        with engine.begin() as connection:
            connection.execute(text(f"DROP SCHEMA {schema} CASCADE"))
        engine.dispose()


@pytest.fixture
def protocol_path() -> Path:
    from labkit.protocol.model import bundled_protocol

    return bundled_protocol("demo-quick")


@pytest.fixture
def trial_metadata() -> dict[str, object]:
    """A complete metadata record for a trial file."""
    return dict(
        study="s",
        participant="P01",
        session=1,
        condition="gui",
        task="placing",
        trial=1,
        protocol_sha256="0" * 64,
        seed=7,
    )
