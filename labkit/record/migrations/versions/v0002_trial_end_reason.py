"""How every trial ended: ``trial.end_reason``.

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-14 05:10:00

Rows recorded before this revision get what their ``abort_reason`` text says (the session runner
wrote ``"<reason>: <detail>"``; a trial found running at resume was ``interrupted: ...`` and
becomes ``crash``, Ctrl-C during a trial ``interrupted``). A complete trial of an older study
keeps ``NULL``: which protocol end it reached was written only into its MCAP file's ``end``
event, which a schema migration does not read.
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None

# (LIKE pattern on abort_reason, end_reason), first match wins.
_BACKFILL = (
    ("interrupted by the experimenter%", "interrupted"),
    ("interrupted%", "crash"),
    ("joystick_lost%", "joystick_lost"),
    ("deadline_missed%", "deadline_missed"),
    ("familiarisation skipped%", "skipped"),
    ("error%", "error"),
)


def upgrade() -> None:
    with op.batch_alter_table("trial") as batch:
        batch.add_column(sa.Column("end_reason", sa.String(length=32), nullable=True))
    trial = sa.table(
        "trial",
        sa.column("state", sa.String),
        sa.column("abort_reason", sa.Text),
        sa.column("end_reason", sa.String),
    )
    for pattern, reason in _BACKFILL:
        op.execute(
            trial.update()
            .where(
                trial.c.state == "aborted",
                trial.c.end_reason.is_(None),
                trial.c.abort_reason.like(pattern),
            )
            .values(end_reason=reason)
        )
    op.execute(
        trial.update()
        .where(trial.c.state == "aborted", trial.c.end_reason.is_(None))
        .values(end_reason="error")
    )


def downgrade() -> None:
    with op.batch_alter_table("trial") as batch:
        batch.drop_column("end_reason")
