"""`exo bag SUBCOMMAND`: bag tools (there is no `ros2 bag` here).

    exo bag info BAG [--json] [--decode-all] [--typestore DISTRO] [--msg-dir DIR]...
    exo bag recover BAG...      (the same as `exo recover-bag BAG...`)
"""
from __future__ import annotations

import importlib
import sys

SUBCOMMANDS = {
    "info": ("exo_bag.info", "storage, files, duration, topics with counts, QoS and whether they decode"),
    "recover": ("exo_bag.recover", "make a killed recorder's bag readable again"),
}


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: exo bag SUBCOMMAND [ARGS...]\n\nsubcommands:\n" + "\n".join(
            f"  {k:<8} {doc}" for k, (_, doc) in SUBCOMMANDS.items()))
        return 0 if argv else 2
    if argv[0] not in SUBCOMMANDS:
        print(f"exo bag: unknown subcommand {argv[0]!r} (one of {', '.join(SUBCOMMANDS)})", file=sys.stderr)
        return 2
    return int(importlib.import_module(SUBCOMMANDS[argv[0]][0]).main(argv[1:]) or 0)


if __name__ == "__main__":
    sys.exit(main())
