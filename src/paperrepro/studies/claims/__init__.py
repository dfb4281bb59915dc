"""The paper's claims and our findings, one small check per claim, and the causes of the failures, each a
correction that is run.

Every claim is an entry of the catalogue (``catalogue/data/claims.toml``, loaded by
:mod:`paperrepro.catalogue.claims`: id, section, kind, measure, tolerance rule, printed value, the paper's
words, config keys, inputs, perturbation); its check, named as the claim (or as its ``check`` field), is a
function of an :class:`Evidence` (pipeline outputs) returning an :class:`Outcome`,
judged by the rule of its kind (:mod:`.judging`).  Nothing here holds a reproduced number.

Modules: :mod:`.evidence` and :mod:`.at_rest` (what the checks read; states at rest),
:mod:`.judging` (one rule per kind of sentence), the checks by section of the paper
(:mod:`.sec1_and_6`, :mod:`.sec2_and_3`, :mod:`.sec4_3`, :mod:`.sec4_4`, :mod:`.sec4_5`,
:mod:`.sec4_6_and_5`, :mod:`.findings`), :mod:`.corrections` (each cause as a correction of the paper or of
our reading of it, applied to the evidence), :mod:`.causes` and :mod:`.distances` (the rows of
``causes.csv``) and :mod:`.claims_csv` (``claims.csv``: every check, each failing row attributed to the
smallest set of corrections under which it holds; the headline).  Importing the package registers
every check.
"""

from paperrepro.catalogue.claims import CLAIM_EXPERIMENTS, verify_checks

from . import findings, sec1_and_6, sec2_and_3, sec4_3, sec4_4, sec4_5, sec4_6_and_5  # noqa: F401  (register the checks)
from .causes import CAUSE_COLUMNS, DESCRIBERS
from .claims_csv import (
    CLAIM_COLUMNS,
    claim_params,
    claims_from_files,
    claims_table,
    headline,
    headline_from_files,
    tolerance_rules,
)
from .corrections import CORRECTIONS, Correction
from .evidence import Evidence, Outcome

verify_checks()  # every catalogued claim has its check: the modules above register them

__all__ = [
    "CLAIM_COLUMNS",
    "CAUSE_COLUMNS",
    "DESCRIBERS",
    "CORRECTIONS",
    "Correction",
    "CLAIM_EXPERIMENTS",
    "Evidence",
    "Outcome",
    "claims_table",
    "claims_from_files",
    "claim_params",
    "headline",
    "headline_from_files",
    "tolerance_rules",
]
