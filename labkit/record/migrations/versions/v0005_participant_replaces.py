"""Who replaced whom: ``participant.replaces_id``.

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-14 06:00:00

With the protocol's ``enrolment.replace_withdrawn`` (default true), a participant enrolled after
someone withdrew or was excluded takes over that person's condition order; ``replaces_id``
holds the ``participant.id`` whose order it refills (``NULL``: a new order). A plain column
(no foreign-key constraint): adding a constraint would make SQLite rebuild the participant
table, which the other tables' foreign keys forbid in a study that has data; the ledger sets it.
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0005"
down_revision = "0004"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.add_column("participant", sa.Column("replaces_id", sa.Integer(), nullable=True))


def downgrade() -> None:
    op.drop_column("participant", "replaces_id")
