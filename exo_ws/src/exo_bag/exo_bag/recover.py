"""`exo recover-bag BAG...`: make a killed recorder's bag readable (``reader.recover_bag``).

Procedure (details in ``reader``): scan each ``*.mcap`` chunk by chunk, keep every complete
chunk, rewrite damaged files with summary + footer (originals kept as ``*.mcap.damaged``),
rebuild ``metadata.yaml`` (custom_data from the ``exo_session`` record).
"""
from __future__ import annotations

import argparse
import sys

from .errors import BagError
from .reader import recover_bag


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo recover-bag", description=__doc__.splitlines()[0])
    ap.add_argument("bags", nargs="+", help="bag directories")
    args = ap.parse_args(argv)
    code = 0
    for bag in args.bags:
        try:
            rep = recover_bag(bag)
        except BagError as exc:
            print(f"exo recover-bag: {exc}", file=sys.stderr)
            code = 1
            continue
        print(f"{bag}: {rep.message_count} messages kept, files rewritten: "
              f"{[p.name for p in rep.rewritten] or 'none'}")
        for topic, n in sorted(rep.counts.items()):
            print(f"  {topic}: {n}")
        for problem in rep.problems:
            print(f"  dropped: {problem}")
    return code


if __name__ == "__main__":
    sys.exit(main())
