#!/usr/bin/env python3
"""Runs a command with its stderr on a pseudo-terminal (stdin and stdout untouched, so
stdout can go to a file or pipe) and copies what it wrote to the terminal into a file.

    pty_stderr.py STDERR_FILE -- COMMAND [ARG...]

Exits with the command's exit code. Used to check that long commands draw their progress
bar when stderr is a terminal (issue 12)."""
import os
import pty
import subprocess
import sys

def main():
    out_path = sys.argv[1]
    assert sys.argv[2] == "--", "usage: pty_stderr.py STDERR_FILE -- COMMAND [ARG...]"
    master, slave = pty.openpty()
    proc = subprocess.Popen(sys.argv[3:], stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 65536)
        except OSError:  # EIO: the terminal's last writer has gone
            break
        if not data:
            break
        chunks.append(data)
    rc = proc.wait()
    os.close(master)
    with open(out_path, "wb") as f:
        f.write(b"".join(chunks))
    sys.exit(rc)

if __name__ == "__main__":
    main()
