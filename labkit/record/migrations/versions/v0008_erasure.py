"""The tombstone of an erased participant (``erasure``).

Revision ID: 0008
Revises: 0007
Create Date: 2026-12-24 03:00:00

With the protocol's ``enrolment.on_withdrawal: erase``, withdrawing a participant deletes their
recordings, answers, demographics and per-trial measures; one ``erasure`` row records who and
when, and how much went. Studies before this revision erased nobody: the table starts empty.
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0008"
down_revision = "0007"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "erasure",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("participant_id", sa.Integer(), sa.ForeignKey("participant.id"), nullable=False),
        sa.Column("erased_utc_ns", sa.BigInteger(), nullable=False),
        sa.Column("recordings", sa.Integer(), nullable=False),
        sa.Column("answers", sa.Integer(), nullable=False),
        sa.UniqueConstraint("participant_id"),
    )


def downgrade() -> None:
    op.drop_table("erasure")
