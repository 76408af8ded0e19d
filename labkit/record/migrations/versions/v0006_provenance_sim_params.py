"""The parameters file a simulated session drew from: ``provenance.sim_params_sha256``.

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-15 06:00:00

``labkit session run --participant sim --sim-params FILE``, ``labkit demo --sim-params FILE``
record the file's sha256 with the session's provenance. Older rows get ``NULL`` (the
protocol's own ``simulated_participant`` spreads, or a person).
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0006"
down_revision = "0005"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("provenance") as batch:
        batch.add_column(sa.Column("sim_params_sha256", sa.String(length=64), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("provenance") as batch:
        batch.drop_column("sim_params_sha256")
