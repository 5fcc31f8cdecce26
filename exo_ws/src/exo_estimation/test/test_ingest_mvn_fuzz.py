"""Fuzz (hypothesis, 1500 inputs here; benchmarks/fuzz_mvn_parser.py runs >= 100 000): the MXTP
parser raises nothing but ParseError on arbitrary or corrupted bytes; the assembler never raises."""
import sys
from pathlib import Path

from hypothesis import HealthCheck, given, settings

sys.path.insert(0, str(Path(__file__).resolve().parents[4] / "benchmarks"))
import fuzz_mvn_parser as fz  # noqa: E402

from exo_estimation.ingest.mvn_assembler import FrameAssembler  # noqa: E402

_ASM = FrameAssembler()


@settings(max_examples=1500, database=None, deadline=None, suppress_health_check=list(HealthCheck))
@given(fz.INPUTS)
def test_parser_never_raises_anything_but_parse_error(data):
    fz.check(data, _ASM)


def test_the_fuzz_corpus_reaches_every_decoder():
    counts = fz.run(800, 1)
    assert {"PoseMessage", "TrackerMessage", "TruncatedDatagram", "BadHeader", "BadItems"} <= set(counts)
