#!/usr/bin/env python3
"""A VNC server that misbehaves, one way per connection, then behaves.

bad_vnc_server.py PORT: the first connections get, in turn, noise instead of a greeting, a
desktop too large to take, a message of an unknown type and a framebuffer update cut short;
every later one gets a well-formed 320x240 desktop of one colour (0x2080c0), named "steady".
"""
import socket
import struct
import sys
import time

WIDTH, HEIGHT, COLOUR = 320, 240, 0x2080C0
BAD_WAYS = ["noise", "huge", "unknown-message", "truncated"]


def read_exact(conn, n):
    data = b""
    while len(data) < n:
        chunk = conn.recv(n - len(data))
        if not chunk:
            raise ConnectionError("client went")
        data += chunk
    return data


def handshake(conn, width, height, name):
    conn.sendall(b"RFB 003.008\n")
    read_exact(conn, 12)
    conn.sendall(bytes([1, 1]))  # one security type: none
    read_exact(conn, 1)
    conn.sendall(struct.pack(">I", 0))  # security result: fine
    read_exact(conn, 1)  # ClientInit
    pixel_format = struct.pack(">BBBBHHHBBB3x", 32, 24, 0, 1, 255, 255, 255, 16, 8, 0)
    conn.sendall(struct.pack(">HH", width, height) + pixel_format +
                 struct.pack(">I", len(name)) + name)


def client_messages(conn):
    """Yields the type of every message the client sends, having read it whole."""
    sizes = {0: 19, 4: 7, 5: 5, 255: 11}
    while True:
        kind = read_exact(conn, 1)[0]
        if kind == 2:  # SetEncodings
            _, count = struct.unpack(">BH", read_exact(conn, 3))
            read_exact(conn, 4 * count)
        elif kind == 3:  # FramebufferUpdateRequest
            read_exact(conn, 9)
        elif kind == 6:  # ClientCutText
            _, length = struct.unpack(">3sI", read_exact(conn, 7))
            read_exact(conn, length)
        elif kind == 251:  # SetDesktopSize
            head = read_exact(conn, 7)
            read_exact(conn, 16 * head[5])
        elif kind in sizes:
            read_exact(conn, sizes[kind])
        else:
            raise ConnectionError("unknown client message %d" % kind)
        yield kind


def raw_update(width, height, colour):
    pixel = struct.pack("<I", colour)
    head = struct.pack(">BxH", 0, 1) + struct.pack(">HHHHi", 0, 0, width, height, 0)
    return head + pixel * (width * height)


def serve(conn, way):
    if way == "noise":
        conn.sendall(bytes(range(256)) * 4)
        time.sleep(0.5)
        return
    if way == "huge":
        handshake(conn, 65535, 65535, b"huge")
    else:
        handshake(conn, WIDTH, HEIGHT, b"steady")
    sent_frame = False
    for kind in client_messages(conn):
        if kind != 3:
            continue
        if way == "unknown-message":
            conn.sendall(bytes([77]) + b"\xde\xad\xbe\xef" * 80)
            time.sleep(0.5)
            return
        if way == "truncated":
            update = raw_update(WIDTH, HEIGHT, COLOUR)
            conn.sendall(update[: len(update) // 3])
            return
        if not sent_frame:
            conn.sendall(raw_update(WIDTH, HEIGHT, COLOUR))
            sent_frame = True


def main():
    listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    listener.bind(("127.0.0.1", int(sys.argv[1])))
    listener.listen(4)
    print("listening", flush=True)
    count = 0
    while True:
        conn, _ = listener.accept()
        way = BAD_WAYS[count] if count < len(BAD_WAYS) else "steady"
        count += 1
        print("connection %d: %s" % (count, way), flush=True)
        try:
            serve(conn, way)
        except (ConnectionError, OSError):
            pass
        finally:
            conn.close()


if __name__ == "__main__":
    main()
