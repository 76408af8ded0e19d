"""Who took part in a session: ``session.participant_kind`` (``human`` or ``sim``).

A report of simulated participants must say so (issue 16); until now the ledger recorded it
only indirectly (a virtual clock). Rows written before this revision stay NULL, and readers
fall back to the clock: the session runner refuses a person on the virtual clock.

Revision ID: 0003
Revises: 0002
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0003"
down_revision = "0002"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("session") as batch:
        batch.add_column(sa.Column("participant_kind", sa.String(length=16), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("session") as batch:
        batch.drop_column("participant_kind")
