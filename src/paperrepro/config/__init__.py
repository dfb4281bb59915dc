"""Configuration: loading files and the schema, the rules of the values, run names and folders.

Every user-facing input (``config/config.yaml``, ``--configfile``, ``--config key=value``) passes
:func:`check_config` before any rule runs; :func:`check_run_folder` (or :func:`run_update`, for a
run updated in place) then judges the run folder. Three modules, one concept each:

- :mod:`paperrepro.config.loading`: strict reading of config files and the packaged schema;
- :mod:`paperrepro.config.rules`: the schema check and the cross-key rules (:func:`check_config`);
- :mod:`paperrepro.config.naming`: automatic run names, recorded run configurations, updates in place.
"""

from paperrepro.config.loading import (
    BRIEF_MAX,
    CONFIG_FILE_MAX,
    RENAMED,
    ConfigError,
    brief,
    load_config_file,
    load_schema,
    paper_defaults,
    safe_load,
)
from paperrepro.config.naming import (
    HISTORY_NAME,
    NAME_MAX,
    PAPER_RUN,
    RUN_MAX,
    check_recorded_run,
    check_run_folder,
    check_run_paths,
    config_digest,
    differences,
    record_history,
    recorded_config,
    run_name,
    run_update,
)
from paperrepro.config.rules import (
    ROLLER_STUDY_NU,
    TAU_ROLLER,
    TAU_SWEEP,
    TAU_VISCOUS,
    check_config,
    range_text,
    readme_table,
)
from paperrepro.paths import RESERVED_RUNS

__all__ = [
    "BRIEF_MAX",
    "CONFIG_FILE_MAX",
    "ConfigError",
    "HISTORY_NAME",
    "NAME_MAX",
    "PAPER_RUN",
    "RENAMED",
    "RESERVED_RUNS",
    "ROLLER_STUDY_NU",
    "RUN_MAX",
    "TAU_ROLLER",
    "TAU_SWEEP",
    "TAU_VISCOUS",
    "brief",
    "check_config",
    "check_recorded_run",
    "check_run_folder",
    "check_run_paths",
    "config_digest",
    "differences",
    "load_config_file",
    "load_schema",
    "paper_defaults",
    "range_text",
    "readme_table",
    "record_history",
    "recorded_config",
    "run_name",
    "run_update",
    "safe_load",
]
