"""Where the dashboard listens: loopback by default, a loud warning beyond it, free-port search."""

from __future__ import annotations

import errno
import ipaddress
import socket

from app.errors import UserError

LOOPBACK_NAMES = {"localhost", "ip6-localhost", "ip6-loopback"}
PORT_SEARCH = 100  # how many ports above the requested one are tried


def is_loopback(host: str) -> bool:
    """Whether ``host`` is reachable only from this machine."""
    if host.lower() in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def exposure_warning(host: str) -> str | None:
    """The warning to print when the dashboard would accept connections from other machines."""
    if is_loopback(host):
        return None
    return (
        f"WARNING: the dashboard is bound to {host}, beyond this machine. Anyone who can reach "
        "this address can watch and steer the (simulated) surgical robot. Bind to 127.0.0.1 "
        "unless the network is trusted."
    )


def check_port(port: int) -> int:
    if not 0 <= port <= 65535:
        raise UserError(f"--port: {port} is not a TCP port (allowed 0..65535, 0 = any free one)")
    return port


def _can_bind(host: str, port: int) -> bool:
    """False when the port is taken; a host this machine cannot listen on is a user error."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as s:
        try:
            s.bind((host, port))
        except OSError as e:
            if e.errno in (errno.EADDRINUSE, errno.EACCES):
                return False
            raise UserError(f"--host: cannot listen on {host!r} ({e.strerror})") from None
    return True


def free_port(host: str, port: int) -> int:
    """``port`` if it can be bound on ``host``, else the next free one above it."""
    check_port(port)
    if port == 0:
        return 0
    for candidate in range(port, min(port + PORT_SEARCH, 65536)):
        if _can_bind(host, candidate):
            return candidate
    raise UserError(f"--port: no free port in {port}..{port + PORT_SEARCH - 1} on {host}")
