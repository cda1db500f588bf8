"""Virtual flight tests: a flow solver as the aerodynamics of the closed-loop aircraft.

The COMSAC paper's pipeline with the parent vortex lattice in the flow solver's place and
the HIFI tables as the database (``docs/vft.md``):

* :mod:`.trim` -- pre-trim on the tables, wake settling, real trim on the flow solver
* :mod:`.accelerations` -- the steady 6-DOF accelerations of any coefficient set
* :mod:`.restart` -- the restart (trim plus flow state) every maneuver starts from
* :mod:`.coupling` -- the parent as a flow solver of the aircraft; the profile drag it lacks
* :mod:`.flights` -- flights from the restart (flow solver) and from the tables' trim
* :mod:`.maneuvers` -- the study's maneuvers and the new ones to validate on
* :mod:`.coefficients`, :mod:`.identification` -- measured coefficients, models, validation
* :mod:`.study` -- the whole study (``fightersim vft``)

Example::

    import fightersim as fs
    from fightersim import vft
    result = vft.run_study(vft.StudySettings(n_panels=500), out="vft_out", progress=True)
    print(result.table_text(1))
"""

from .accelerations import AccelerationResidual, SteadyAccelerations
from .coefficients import coefficient_history
from .coupling import parent_aero, profile_drag
from .flights import DEFAULT_DT, fly_restart, fly_tables
from .identification import LATERAL_MODELS, LONGITUDINAL_MODELS, identify, validate
from .maneuvers import STUDY_MANEUVERS, VALIDATION_MANEUVERS, study_maneuver
from .restart import Restart, verify_restart
from .study import TABLES, StudyResult, StudySettings, load_published, prepare_restart, run_study
from .trim import ACCEL_TOL_G, RATE_TOL, RealTrim, pre_trim, real_trim, settle

__all__ = ["SteadyAccelerations", "AccelerationResidual", "coefficient_history", "parent_aero", "profile_drag",
           "DEFAULT_DT", "fly_restart", "fly_tables", "LONGITUDINAL_MODELS", "LATERAL_MODELS", "identify", "validate",
           "STUDY_MANEUVERS", "VALIDATION_MANEUVERS", "study_maneuver", "Restart", "verify_restart", "TABLES",
           "StudyResult", "StudySettings", "load_published", "prepare_restart", "run_study", "ACCEL_TOL_G",
           "RATE_TOL", "RealTrim", "pre_trim", "real_trim", "settle"]
