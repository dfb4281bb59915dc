"""The paper's words of every claim: found verbatim in the paper's text, one per paper claim, none for findings."""

from pathlib import Path

import pytest

from paperrepro.catalogue.claims import CLAIMS
from paperrepro.catalogue.quotes import QUOTES, normalise, quote_of

PAPER_TXT = Path(__file__).resolve().parents[2] / "shared" / "paper" / "paper.txt"


def test_every_paper_claim_has_a_quote_and_a_place():
    for c in CLAIMS:
        where, quote = quote_of(c.claim_id)
        if c.kind == "paper":
            assert len(quote) >= 30 and where, c.claim_id
        else:
            assert c.claim_id not in QUOTES or not quote_of(c.claim_id)[1]
    assert set(QUOTES) <= {c.claim_id for c in CLAIMS}


@pytest.mark.skipif(not PAPER_TXT.exists(), reason="the paper's text is not on this machine")
def test_every_quote_is_found_verbatim_in_the_paper():
    text = normalise(PAPER_TXT.read_text())
    missing = [cid for cid, (_, q) in QUOTES.items() if normalise(q) not in text]
    assert not missing


def test_normalise_only_collapses_whitespace():
    assert normalise("a  b\n c") == "a b c"
    assert normalise("x$\\Delta$") == "x$\\Delta$"
