"""TLS for the live server off loopback: the lab's certificate, or one labkit makes for the study.

WebXR needs a secure context, so a headset that is not on the lab PC itself must load the page
over ``https://`` and the stream over ``wss://``. A lab with its own certificate authority
passes its certificate and key; otherwise :func:`study_certificate` makes a self-signed
certificate once per study (``<study>/live/tls/``, :func:`labkit.record.paths.live_files`; valid
for the PC's names and addresses) that the experimenter installs once on the headset (see
``hololens/README.md``). Sessions, ``devices check`` and ``live replay`` all use that one.
"""

from __future__ import annotations

import ipaddress
import shutil
import socket
import ssl
import subprocess
from dataclasses import dataclass
from pathlib import Path

from labkit.live.proxy import LiveServerError

__all__ = ["TlsFiles", "is_loopback", "lan_address", "ssl_context", "study_certificate"]


@dataclass(frozen=True)
class TlsFiles:
    """A PEM certificate (chain) and its private key."""

    cert: Path
    key: Path


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and the loopback addresses.

    Examples
    --------
    >>> is_loopback("127.0.0.1"), is_loopback("localhost"), is_loopback("0.0.0.0")
    (True, True, False)
    """
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def lan_address() -> str:
    """This PC's address on its default route (what a headset on the lab network reaches)."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        try:
            probe.connect(("192.0.2.1", 9))  # a route lookup only: UDP connect sends nothing
            return str(probe.getsockname()[0])
        except OSError:
            return socket.gethostbyname(socket.gethostname())


def ssl_context(files: TlsFiles) -> ssl.SSLContext:
    """A server context from ``files``; a missing or bad file is one clear error."""
    for what, path in (("certificate", files.cert), ("key", files.key)):
        if not path.is_file():
            raise LiveServerError(
                f"TLS {what} missing: {path} does not exist; give the lab's certificate with "
                "--tls-cert/--tls-key, or omit both to let labkit make one for the study"
            )
    context = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
    context.minimum_version = ssl.TLSVersion.TLSv1_2
    try:
        context.load_cert_chain(files.cert, files.key)
    except (ssl.SSLError, OSError) as error:
        raise LiveServerError(
            f"TLS certificate {files.cert} and key {files.key} do not load: {error}; give a PEM "
            "certificate and its matching private key"
        ) from None
    return context


def study_certificate(folder: Path, host: str) -> TlsFiles:
    """The study's self-signed certificate in ``folder``, made (with ``openssl``) if absent.

    It names ``localhost``, this PC's host name, ``host`` and its LAN address, and is valid for
    two years. The key is readable by its owner only.
    """
    files = TlsFiles(folder / "cert.pem", folder / "key.pem")
    if files.cert.is_file() and files.key.is_file():
        return files
    openssl = shutil.which("openssl")
    if openssl is None:
        raise LiveServerError(
            "TLS certificate missing and openssl is not installed to make one; install openssl "
            "(apt-get install openssl) or give the lab's certificate with --tls-cert/--tls-key"
        )
    names = {"DNS:localhost", f"DNS:{socket.gethostname()}", "IP:127.0.0.1"}
    for candidate in (host, lan_address()):
        if candidate in ("", "0.0.0.0", "::"):
            continue
        try:
            ipaddress.ip_address(candidate)
            names.add(f"IP:{candidate}")
        except ValueError:
            names.add(f"DNS:{candidate}")
    folder.mkdir(parents=True, exist_ok=True)
    result = subprocess.run(
        [
            openssl,
            "req",
            "-x509",
            "-newkey",
            "ec",
            "-pkeyopt",
            "ec_paramgen_curve:prime256v1",
            "-nodes",
            "-days",
            "730",
            "-subj",
            "/CN=labkit live server",
            "-addext",
            "subjectAltName=" + ",".join(sorted(names)),
            "-addext",
            "basicConstraints=critical,CA:TRUE",
            "-keyout",
            str(files.key),
            "-out",
            str(files.cert),
        ],
        capture_output=True,
        text=True,
        check=False,
        timeout=60,
    )
    if result.returncode != 0:
        raise LiveServerError(
            f"openssl could not make the study's certificate in {folder}: "
            f"{result.stderr.strip().splitlines()[-1] if result.stderr.strip() else 'failed'}"
        )
    files.key.chmod(0o600)
    return files
