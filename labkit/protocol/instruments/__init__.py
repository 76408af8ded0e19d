"""labkit's bundled questionnaire instruments, each with its published items and scoring.

* :mod:`~labkit.protocol.instruments.nasa_tlx` — raw NASA-TLX (Hart & Staveland 1988; Hart 2006);
* :mod:`~labkit.protocol.instruments.sus` — the System Usability Scale (Brooke 1996);
* :mod:`~labkit.protocol.instruments.godspeed` — the Godspeed questionnaire (Bartneck et al. 2009).

They are ``labkit.instruments`` entry points of labkit's own ``pyproject.toml``, found the
same way as a plugin's (:mod:`labkit.plugins`).
"""
