import socket

import pytest

from app.errors import UserError
from app.ui.control_lock import ControlLock
from app.ui.ports import exposure_warning, free_port, is_loopback


def test_loopback_hosts_are_recognised():
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.5")
    assert exposure_warning("127.0.0.1") is None
    assert "WARNING" in exposure_warning("0.0.0.0") and "0.0.0.0" in exposure_warning("0.0.0.0")


def test_a_taken_port_gives_the_next_free_one():
    with socket.socket() as held:
        held.bind(("127.0.0.1", 0))
        held.listen()
        taken = held.getsockname()[1]
        got = free_port("127.0.0.1", taken)
        assert got > taken


@pytest.mark.parametrize("port", [-1, 70000])
def test_bad_port_is_a_user_error(port):
    with pytest.raises(UserError, match="--port"):
        free_port("127.0.0.1", port)


def test_unusable_host_is_a_user_error():
    with pytest.raises(UserError, match="--host"):
        free_port("no-such-host.invalid", 8080)


def test_control_lock_one_holder_at_a_time():
    lock = ControlLock()
    assert lock.holder is None and not lock.allows(1) and lock.allows(None)
    assert lock.take(1) is None and lock.allows(1) and not lock.allows(2)
    assert lock.take(2) == 1 and lock.allows(2) and not lock.allows(1)
    assert not lock.release(1) and lock.holder == 2
    assert lock.release(2) and lock.holder is None
    assert "Take control" in lock.refusal()
