"""Who replaced whom: ``participant.replaces_id``.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-14 06:00:00

With the protocol's ``enrolment.replace_withdrawn`` (default true), a participant enrolled after
someone withdrew or was excluded takes over that person's condition order; ``replaces_id``
points at the participant whose order it refills (``NULL``: a new order).
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0004"
down_revision = "0003"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("participant") as batch:
        batch.add_column(sa.Column("replaces_id", sa.Integer(), nullable=True))
        batch.create_foreign_key("fk_participant_replaces", "participant", ["replaces_id"],
                                 ["id"])


def downgrade() -> None:
    with op.batch_alter_table("participant") as batch:
        batch.drop_constraint("fk_participant_replaces", type_="foreignkey")
        batch.drop_column("replaces_id")
