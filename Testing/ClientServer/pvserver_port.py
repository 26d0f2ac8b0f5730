"""A free local port for a test's pvserver, and whether the pvserver listens on it yet.

Shared by the scripts that start a pvserver on this machine (run_client_server.py,
run_scrub_server.py, Testing/GUI/run_gui_against_pvserver.py)."""
import socket


def free_port():
    """A port nothing listens on now (the kernel's pick); pvserver binds it just after."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def listening(port):
    """True when a socket listens on `port` (read from /proc/net/tcp*, without connecting:
    pvserver takes the first connection as its client)."""
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            with open(table) as f:
                next(f)
                for line in f:
                    fields = line.split()
                    if int(fields[1].rsplit(":", 1)[1], 16) == port and fields[3] == "0A":
                        return True
        except FileNotFoundError:
            continue
    return False
