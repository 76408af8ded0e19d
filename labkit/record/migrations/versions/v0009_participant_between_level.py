"""A participant's level of the between-subjects factor: ``participant.between_level``.

Revision ID: 0009
Revises: 0008
Create Date: 2026-12-24 07:00:00

A protocol's ``design.between`` factor (e.g. operator experience) gives each participant one
level, allocated at enrolment (balanced: permuted blocks in enrolment order) and kept here, as
the condition order is. ``NULL`` when the protocol has no between factor, and in every study
made before this revision (none could have one).
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0009"
down_revision = "0008"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.add_column("participant", sa.Column("between_level", sa.String(64), nullable=True))


def downgrade() -> None:
    op.drop_column("participant", "between_level")
