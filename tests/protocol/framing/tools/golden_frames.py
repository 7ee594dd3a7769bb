#!/usr/bin/env python3
"""Generates the golden frames quoted in protocol/*/README.md, independently of our C++ codec.

Payloads are packed with struct.pack('<...') from the README field tables; the frame CRC is
binascii.crc_hqx(body, 0xFFFF), which is CRC-16/CCITT-FALSE (= CRC-16/IBM-3740, Greg Cook's
CRC catalogue, check 0x29B1); the map checksum is zlib.crc32 (CRC-32/ISO-HDLC, check
0xCBF43926). Run with --check to verify that every README still quotes these bytes.
"""
import binascii
import pathlib
import struct
import sys
import zlib


def frame(link, version, source, seq, msg_id, payload):
    body = bytes([link, version, source, seq, msg_id, len(payload)]) + payload
    crc = binascii.crc_hqx(body, 0xFFFF)
    return bytes([0xA5, 0x5A]) + body + bytes([crc & 0xFF, crc >> 8])


def hexs(b):
    return " ".join(f"{x:02X}" for x in b)


def map_line(i, axis, offset, frm, to, points):
    return struct.pack("<HBiiiH", i, axis, offset, frm, to, points)


VECTORS = {
    "protocol/framing/README.md": [frame(1, 1, 7, 42, 0x10, bytes([1, 2, 3]))],
    "protocol/quadlink/README.md": [
        frame(1, 1, 1, 5, 0x10, struct.pack("<IihhhhHBBB", 123456, 1500, -250, 1571, -35, 70, 11100, 1, 0, 0x07)),
        frame(1, 1, 2, 0, 0x20, struct.pack("<IhhhhB", 2000, 16384, -32767, 3277, 0, 1)),
    ],
    "protocol/boardlink/README.md": [
        # version 4 (3: Pose's measured-axis flags, NavState's velocity; 4: NavFaults' flight counters)
        frame(2, 4, 2, 9, 0x10, struct.pack("<IiihhhBB", 5000, 2500, -1200, -785, 300, -40, 87, 0x0B)),
        frame(2, 4, 3, 0, 0x20, struct.pack("<IBBihBhh", 5200, 4, 1, 1800, 12, 0x0D, 250, -30)),
        frame(2, 4, 2, 10, 0x11, struct.pack("<IHHHHhB", 5000, 1480, 0, 2210, 4000, -350, 0x0D)),
        # NavFaults (added in version 2; stop timeouts and unmatched poses in version 4)
        frame(2, 4, 3, 4, 0x22, struct.pack("<I9HBHH", 41000, 1, 2, 1, 1, 12, 9874, 3, 17, 2, 0x06, 3, 5)),
    ],
    "protocol/telemetry/README.md": [
        # version 4 (FaultCounters: 25 counters)
        frame(3, 4, 2, 0, 0x20, struct.pack("<IB", 42, 1) + map_line(7, 1, -2000, 500, 4500, 37)),
        frame(3, 4, 3, 1, 0x40, struct.pack("<IB", 1234, 2) + b"heading lost"),
        frame(3, 4, 2, 5, 0x41, struct.pack("<I25H", 60000, 19, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 20, 40, 131, 1,
                                            1, 2, 1, 1, 12, 3, 5, 2)),
    ],
    "protocol/lockstep/README.md": [
        frame(4, 1, 1, 3, 0x10, struct.pack("<QBQQQ", 1250000, 3, 4096, 620, 0)),
        frame(4, 1, 1, 0, 0x01, struct.pack("<BQBBBB", 1, 0, 3, 0, 1, 2)),
    ],
}

MAP_LINES = [(1, 1, -2000, 0, 4000, 40), (3, 0, 1000, -500, 2500, 12), (12, 0, 5200, 100, 300, 2)]
MAP_CRC = zlib.crc32(b"".join(map_line(*l) for l in sorted(MAP_LINES)))


def main():
    assert binascii.crc_hqx(b"123456789", 0xFFFF) == 0x29B1
    assert zlib.crc32(b"123456789") == 0xCBF43926
    root = pathlib.Path(__file__).resolve().parents[4]
    ok = True
    for readme, frames in VECTORS.items():
        text = (root / readme).read_text() if "--check" in sys.argv else ""
        for f in frames:
            print(f"{readme}: {hexs(f)}")
            if "--check" in sys.argv and hexs(f) not in text:
                print(f"  MISSING from {readme}")
                ok = False
    print(f"protocol/telemetry/README.md map checksum: 0x{MAP_CRC:08X}")
    if "--check" in sys.argv and f"0x{MAP_CRC:08X}" not in (root / "protocol/telemetry/README.md").read_text():
        print("  map checksum MISSING from protocol/telemetry/README.md")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
