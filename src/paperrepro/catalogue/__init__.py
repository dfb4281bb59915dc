"""The catalogue: experiments, figures, claims and sweep keys, standard library only.

Together with :mod:`paperrepro.config` and :mod:`paperrepro.runlock` it is all the workflow
imports at parse time.
"""
