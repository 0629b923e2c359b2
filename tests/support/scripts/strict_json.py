#!/usr/bin/env python3
"""Parses each FILE as strict JSON (RFC 8259): UTF-8 only, no NaN/Infinity,
no duplicate keys, nothing after the value. Exit 1 naming the first file
and what is wrong with it.  usage: strict_json.py FILE...  ('-' = stdin)"""
import json
import sys


def reject_constant(name):
    raise ValueError(f"non-finite number {name} (JSON has none)")


def reject_duplicates(pairs):
    seen = set()
    for key, _ in pairs:
        if key in seen:
            raise ValueError(f"duplicate key {key!r}")
        seen.add(key)
    return dict(pairs)


def main(paths):
    if not paths:
        print(__doc__, file=sys.stderr)
        return 2
    for path in paths:
        raw = sys.stdin.buffer.read() if path == "-" else open(path, "rb").read()
        try:
            text = raw.decode("utf-8")
            json.loads(text, parse_constant=reject_constant, object_pairs_hook=reject_duplicates)
        except (UnicodeDecodeError, ValueError) as e:
            print(f"strict_json: {path}: {e}", file=sys.stderr)
            return 1
        print(f"strict_json: {path}: ok ({len(raw)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
