"""The wristband of each session (``session.wristband``) and degraded trials (``trial.degraded``).

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-15 06:00:00

``session.wristband`` is ``sim`` (the simulated twin) or the serial port a session's haptic
prompts went to (``/dev/rfcomm0@115200``); sessions recorded before this revision ran on the
twin, so they get ``sim``. ``trial.degraded`` is true when a device fault that did not stop the
trial (a wristband fault: a refused or lost prompt, a fail-safe, a reset, a lost link) happened
during it; older trials get ``false`` (no such fault could be recorded then).
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0007"
down_revision = "0006"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("session") as batch:
        batch.add_column(
            sa.Column("wristband", sa.String(length=200), nullable=False, server_default="sim")
        )
    with op.batch_alter_table("trial") as batch:
        batch.add_column(
            sa.Column("degraded", sa.Boolean(), nullable=False, server_default=sa.false())
        )


def downgrade() -> None:
    with op.batch_alter_table("trial") as batch:
        batch.drop_column("degraded")
    with op.batch_alter_table("session") as batch:
        batch.drop_column("wristband")
