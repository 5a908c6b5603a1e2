"""The pose-graph SLAM's settings, one model per part (m, rad; sigmas ordered x, y, theta).

Each field's comment says what it does. Why a default was chosen, with its evidence, is in the
decision records (``docs/decisions/``: 0002-0005 and 0016); the named presets of the matrices
(``bench/presets/slam/``) override a few of them.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, model_validator

from localizers.backends.base import BackEndConfig
from localizers.core.radar_inertial import RIOSettings
from localizers.icp.base import ICPConfig
from localizers.mapping.occupancy import MapperConfig
from ragnnarok.config import NonNeg3, Pos3, StrictConfig, tuple_of


class KeyframeConfig(StrictConfig):
    """A keyframe at the first frame, then every ``dist_m`` or ``rot_rad`` of odometry motion."""

    dist_m: float = Field(0.5, gt=0)
    rot_rad: float = Field(0.35, gt=0)


class OdometryConfig(StrictConfig):
    """The odometry factor between consecutive keyframes and the odometry's bias state.

    ``source``: where the odometry poses come from: the sequence's own (``wheel``: wheel odometry,
    or a log's odometry poses), or radar-inertial odometry (``rio``: Doppler speed and gyro, with
    the ``rio`` settings) for recordings without wheels."""

    source: Literal["wheel", "rio"] = "wheel"
    rio: RIOSettings = Field(default_factory=RIOSettings)
    sigma_base: Pos3 = (0.01, 0.01, 0.002)  # sigma = sigma_base + sigma_per_m * (m driven + rad turned)
    sigma_per_m: NonNeg3 = (0.01, 0.01, 0.003)
    # a bias state per keyframe (scale error, heading drift per metre, turn scale error; 1, rad/m,
    # rad/rad) that corrects each increment: localizers/backends/odometry_bias.py. False: raw increments.
    # Unset, it is on for wheel odometry and off for rio (a wheel's error model; rio carries its gyro
    # bias in its own state: decision 0023)
    bias: bool = True
    bias_prior_sigma: Pos3 = (0.05, 0.05, 0.05)  # the bias's zero-mean prior at the first keyframe
    bias_walk: Pos3 = (0.0005, 0.0005, 0.0005)  # its random walk: sigma per sqrt(m) driven

    @model_validator(mode="before")
    @classmethod
    def _bias_default_by_source(cls, data: Any) -> Any:
        if isinstance(data, dict) and data.get("source") == "rio" and "bias" not in data:
            return {**data, "bias": False}
        return data


class ScanFactorConfig(StrictConfig):
    """ICP of each keyframe's scan against a submap of the keyframes before it."""

    icp: ICPConfig = Field(default_factory=lambda: ICPConfig(engine="p2l", max_correspondence_m=0.5,
                                                             trim_ratio=0.9, min_pairs=20, max_iterations=30))
    submap_keyframes: int = Field(5, ge=1)  # the submap: this many keyframes before, in the last one's frame
    sigma: Pos3 = (0.03, 0.03, 0.01)  # with covariance 'icp': the floor added to the ICP covariance
    covariance: Literal["icp", "fixed"] = "icp"  # 'icp': the matcher's own covariance; 'fixed': sigma only
    min_fitness: float = Field(0.5, ge=0, le=1)  # a match below this fitness makes no factor
    # every match also starts at these heading offsets from the odometry guess; the lowest RMSE is kept
    # (the simulator presets and reference maps: +/- 1 and 2 deg; decision 0020)
    start_yaw_offsets_rad: tuple_of(float) = ()
    # below this fitness, also start from the last matched motion and these heading offsets (0 = off)
    good_fitness: float = Field(0.0, ge=0, le=1)
    yaw_seeds_rad: tuple_of(float) = (-0.35, -0.17, 0.17, 0.35)


class CorrelativeConfig(StrictConfig):
    """Where ICP from the prediction finds no closure: a correlative grid search gives it another start."""

    half_width_m: float = Field(6.0, ge=0)  # at most this half-width of the 3-sigma window (0 = off)
    step_m: float = Field(0.3, gt=0)  # translation step and hit radius
    search: Literal["bnb", "exhaustive"] = "bnb"  # branch and bound: the exhaustive search's best score, faster
    per_keyframe: int = Field(1, ge=0)  # at most this many searches per keyframe


class LoopConfig(StrictConfig):
    """Loop closures: candidates near the current estimate, verified by ICP, a chi-square gate and
    an aliasing test."""

    every: int = Field(2, ge=1)  # search at every n-th keyframe
    min_gap: int = Field(40, ge=1)  # candidates at least this many keyframes back
    # candidates within radius_m + 3 sigma of the drift since them (drift_per_sqrt_m[0] * sqrt(path)),
    # at most search_max_m; the nearest `candidates` of them, candidate_gap keyframes apart, are verified
    radius_m: float = Field(3.0, gt=0)
    search_max_m: float = Field(15.0, gt=0)
    drift_per_sqrt_m: NonNeg3 = (0.1, 0.1, 0.05)
    candidates: int = Field(3, ge=1)
    candidate_gap: int = Field(10, ge=1)
    max_per_keyframe: int = Field(1, ge=1)  # stop verifying a keyframe's candidates after this many closures
    # skip a candidate whose scan at the prediction has fewer points near its submap than this share
    min_overlap: float = Field(0.3, ge=0, le=1)
    icp: ICPConfig = Field(default_factory=lambda: ICPConfig(engine="p2l", max_correspondence_m=0.5,
                                                             trim_ratio=0.9, min_pairs=30, max_iterations=40))
    # where the predicted heading is uncertain (2 sigma above 0.15 rad), ICP also starts from headings
    # spread over +/- 2 sigma, at most this many starts (1 = off)
    yaw_seeds: int = Field(1, ge=1)
    min_fitness: float = Field(0.6, ge=0, le=1)
    max_rmse_m: float = Field(0.05, gt=0)  # point-to-line RMSE
    chi2_p: float = Field(0.999, gt=0, lt=1)  # the gate of the match against the prediction
    sigma: Pos3 = (0.05, 0.05, 0.02)  # a closure factor's sigmas
    # aliasing test: refuse a closure when ICP started this far to either side along the match's
    # least-constrained direction lands on another pose that fits about as well (0 = off)
    ambiguity_m: float = Field(1.0, ge=0)
    ambiguity_fitness: float = Field(0.05, ge=0, le=1)  # "about as well": fitness within this
    correlative: CorrelativeConfig = Field(default_factory=CorrelativeConfig)


class RevisitConfig(StrictConfig):
    """After the optimisation, every keyframe matched against each earlier place within
    ``radius_m`` of it on the optimised map (the loop search's candidates, ICP and thresholds:
    ``loops.candidates``, ``candidate_gap``, ``icp``, ``min_fitness``, ``max_rmse_m``, ``sigma``);
    kept where ICP moves the relative pose by at most ``max_shift_m`` and ``max_turn_rad``, as
    factors the final GNC may switch off (``localizers/backends/slam/revisits.py``)."""

    enabled: bool = True
    radius_m: float = Field(3.0, gt=0)
    max_shift_m: float = Field(0.3, gt=0)
    max_turn_rad: float = Field(0.05, gt=0)


class OptimiserConfig(StrictConfig):
    """``isam2``: an iSAM2 estimate at every ``isam2_every``-th keyframe and before each loop search
    (which uses it); ``batch``: the chained estimate, Levenberg-Marquardt once at the end.
    ``robust``: the kernel of the scan and loop factors. ``final_gnc``: graduated non-convexity
    (truncated least squares) over the pose graph afterwards, odometry factors known inliers: it
    switches false closures off.
    ``gnc_unknowns``: the factors GNC may switch off, the closures (``loops``; the scan factors then
    known inliers too) or the closures and the scan factors (``loops_and_scans``)."""

    mode: Literal["isam2", "batch"] = "isam2"
    # with isam2: give the new factors to iSAM2 every this many keyframes, and before every keyframe
    # that searches for loops (in between, the submaps use the poses of the last update and the chain)
    isam2_every: int = Field(1, ge=1)
    robust: Literal["huber", "cauchy", "none"] = "huber"
    final_gnc: bool = True
    gnc_unknowns: Literal["loops", "loops_and_scans"] = "loops_and_scans"


class SLAMConfig(BackEndConfig):
    """Pose-graph SLAM settings, one part each (see the part's model)."""

    keyframes: KeyframeConfig = Field(default_factory=KeyframeConfig)
    odometry: OdometryConfig = Field(default_factory=OdometryConfig)
    scan: ScanFactorConfig = Field(default_factory=ScanFactorConfig)
    loops: LoopConfig = Field(default_factory=LoopConfig)
    revisits: RevisitConfig = Field(default_factory=RevisitConfig)
    optimiser: OptimiserConfig = Field(default_factory=OptimiserConfig)
    # 'compiled': point-to-line ICP and the correlative branch and bound in numba (the same steps,
    # poses equal to rounding); 'numpy': the numpy loops
    icp_kernel: Literal["compiled", "numpy"] = "compiled"
    # the map built from the clouds at the SLAM poses (compared with the reference map)
    map: MapperConfig = Field(default_factory=lambda: MapperConfig(resolution=0.1, max_range_m=10.0))

    @model_validator(mode="after")
    def _revisits_need_gnc(self) -> "SLAMConfig":
        if self.revisits.enabled and not self.optimiser.final_gnc:
            raise ValueError("revisits.enabled needs optimiser.final_gnc (GNC is what switches a wrong revisit "
                             "factor off)")
        return self
