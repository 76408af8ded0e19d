"""A questionnaire answer may be missing: "prefer not to answer" is stored as NULL.

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-14 05:55:00

Only items for which the protocol offers "prefer not to answer" can have a NULL ``answer.value``
(the session runner and the ledger check this); a number is never stored for a declined item.
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0004"
down_revision = "0003"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("answer") as batch:
        batch.alter_column("value", existing_type=sa.Integer(), nullable=True)


def downgrade() -> None:
    with op.batch_alter_table("answer") as batch:
        batch.alter_column("value", existing_type=sa.Integer(), nullable=False)
