"""The protocols and the protocol schema shipped inside the package (data only, no code).

Byte-identical copies of ``protocols/*.yaml`` and ``data_schema/protocol.schema.json`` at the
repository's top, so an installed labkit finds them; a test keeps the copies in step. Use
:func:`labkit.spec.protocol.bundled_protocol` to locate one.
"""

__all__: list[str] = []
