"""The parts of the env docstrings shared by all tasks (actions, common observations).

Each task module writes its own docstring from these pieces, so the tables are declared once;
``tests/python/test_env_docs.py`` checks them against the Rust observation layout.
"""

ACTION_SPACE = """
    ## Action Space

    ``Box(-1, 1, (4,), float32)``, scaled linearly to the surface ranges of the book's data
    envelope (Stevens & Lewis, 3rd ed., App. A) and held for one agent step. Values outside
    [-1, 1] are clipped; NaN/Inf or a wrong shape raise ``ValueError``. The actions are
    *commands*: with ``actuators=True`` (the default) the elevator, aileron and rudder move
    through the book's servos — first-order lags 20.2/(s + 20.2) with rate limits 60, 80 and
    120 °/s and the position limits below (Stevens & Lewis Sec. 4.x; ``acsim::actuator``);
    the throttle is direct (the engine has its own lag). ``info["surfaces"]`` has the
    positions the aircraft sees.

    | Num | Action   | -1       | +1       | Unit | Sign convention (book)            |
    |-----|----------|----------|----------|------|-----------------------------------|
    | 0   | elevator | -25      | +25      | deg  | positive trailing edge down: pitches the nose **down** |
    | 1   | aileron  | -21.5    | +21.5    | deg  | positive rolls **left**           |
    | 2   | rudder   | -30      | +30      | deg  | positive yaws **left**            |
    | 3   | throttle | 0        | 1        | 1    | throttle lever position           |
"""

COMMON_OBS = """
    | Num | Observation     | Physical quantity (unit)                 | Normalization           |
    |-----|-----------------|------------------------------------------|-------------------------|
    | 0   | vt_error        | airspeed − reference airspeed (ft/s)     | ÷ 100                   |
    | 1   | alpha           | angle of attack α (rad)                  | ÷ 0.35                  |
    | 2   | beta            | sideslip β (rad)                         | ÷ 0.1                   |
    | 3   | sin_phi         | sin of roll angle φ                      | —                       |
    | 4   | cos_phi         | cos of roll angle φ                      | —                       |
    | 5   | theta           | pitch angle θ (rad)                      | ÷ 0.5                   |
    | 6   | p               | body roll rate (rad/s)                   | ÷ 1                     |
    | 7   | q               | body pitch rate (rad/s)                  | ÷ 0.5                   |
    | 8   | r               | body yaw rate (rad/s)                    | ÷ 0.5                   |
    | 9   | h_dot           | climb rate (ft/s)                        | ÷ 100                   |
    | 10  | power           | engine power (%)                         | ÷ 100                   |
    | 11  | prev_elevator   | previous action 0                        | —                       |
    | 12  | prev_aileron    | previous action 1                        | —                       |
    | 13  | prev_rudder     | previous action 2                        | —                       |
    | 14  | prev_throttle   | previous action 3                        | —                       |"""

INFO = """
    ## Info

    Every ``reset`` and ``step`` returns a fresh dict with the full physical state:
    ``t_s`` (s), ``state`` (13 float64 in ``acsim.STATE_NAMES`` order: vt_fps, alpha_rad,
    beta_rad, phi_rad, theta_rad, psi_rad, p_rps, q_rps, r_rps, north_ft, east_ft, alt_ft,
    power_pct), ``controls`` (4, ``acsim.CONTROL_NAMES``: throttle, elevator_deg,
    aileron_deg, rudder_deg; the commands), ``surfaces`` (4, same order: the positions the
    aircraft sees — the actuator states, equal to ``controls`` with ``actuators=False``),
    ``outputs`` (6, ``acsim.OUTPUT_NAMES``: an_g, alat_g, mach, qbar_psf, thrust_lbf,
    an_pilot_g), ``target`` (the task's targets, below), one ``reward_<term>`` float
    per reward term (zeros after a reset) and ``termination_reason`` (int, index into
    ``acsim.TERMINATION_REASONS``: running, crash, envelope, domain, success).
"""

EPISODE_END = """
    ## Episode End

    *Termination* (``terminated=True``) only when the aircraft
    1. crashes: altitude below 0 ft (``termination_reason`` 1);
    2. leaves the envelope: α outside [-10°, 45°] or β outside [-30°, 30°] (the data
       envelope), airspeed outside [150, 1500] ft/s or altitude above 45 000 ft (2);
    3. leaves the equations' domain (e.g. |θ| → 90°) (3);{success}

    *Truncation* (``truncated=True``) only at the time limit: ``max_episode_steps`` agent steps
    ({steps} by default = {seconds:g} s at 10 Hz), applied by ``gymnasium.make``'s ``TimeLimit``
    and by the vector env itself.
"""

ARGUMENTS = """
    ## Arguments

    ``gymnasium.make("{id}", render_mode=None, agent_hz=10.0, sim_hz=100.0, xcg=0.3,
    trim_vt_fps=500.0, trim_alt_ft=10000.0, reset_noise_scale=1.0, actuators=True,
    randomize=None, rrd_path=None)``

    | Parameter           | Default  | Description                                                  |
    |---------------------|----------|--------------------------------------------------------------|
    | render_mode         | None     | ``"rgb_array"`` (attitude indicator + ground track, 200×400) or ``"rerun"`` (each episode recorded to an ``.rrd`` file) |
    | agent_hz            | 10.0     | agent (action) rate, Hz                                      |
    | sim_hz              | 100.0    | internal RK4 rate, Hz (sub-steps = sim_hz / agent_hz)         |
    | xcg                 | 0.3      | c.g. position, fraction of c̄ (0.35 is the book's reference; it is slightly unstable open loop) |
    | trim_vt_fps         | 500.0    | airspeed of the trimmed starting condition, ft/s             |
    | trim_alt_ft         | 10000.0  | altitude of the trimmed starting condition, ft               |
    | reset_noise_scale   | 1.0      | scale of all reset perturbations (0: start exactly at trim, fixed targets) |
    | actuators           | True     | fly the book's surface servos (lag 1/20.2 s, rate and position limits); ``False``: the surfaces follow the actions instantly |
    | randomize           | None     | domain randomization: a dict of distributions shaped like the reset options (``{{"wind_ned_fps": [(-30, 30), (-30, 30), 0.0], "turbulence": ["none", "light"], "state": {{"vt_fps": (450, 550)}}}}``) or a callable ``f(np_random) -> options``, drawn at every reset (autoresets included) from ``np_random``; see ``acsim.envs.randomize`` |
    | rrd_path            | None     | ``"rerun"`` mode: file name template with ``{{episode}}`` (default ``acsim_recordings/<Env>-<pid>-<id>-{{episode:04d}}.rrd``) |

    ``reset(options=...)`` overrides the sampled initial condition and targets:
    ``{{"state": {{"alt_ft": 12000.0, ...}}, "controls": {{"throttle": 0.2}}, "target": {{...}}}}``
    (names as in ``acsim.STATE_NAMES``, ``acsim.CONTROL_NAMES`` and the targets below){extra}
    It also sets the episode's air: ``"wind_ned_fps": [north, east, down]`` (steady wind, ft/s;
    the aerodynamics see the air-relative velocity, the ground track drifts) and
    ``"turbulence": "light" | "moderate" | "severe" | "none" | None`` (Dryden, MIL-F-8785C,
    seeded from the reset's ``np_random`` draw, so ``reset(seed=...)`` repeats the gusts).
    Options given here win over those drawn by ``randomize`` (per name inside ``state``,
    ``controls`` and ``target``). Bad options raise ``ValueError`` naming the option.
"""

VECTOR = """
    ## Vectorized environment

    ``gymnasium.make_vec("{id}", num_envs=N)`` returns the native ``{vec}``: all aircraft
    stepped in Rust on ``num_threads`` threads (default: the CPU count) with the GIL released,
    ``NEXT_STEP`` autoreset (``autoreset_mode="same_step"`` optional). It is a drop-in
    replacement for ``SyncVectorEnv`` of this env (``vectorization_mode="sync"``): same sub-env
    seeds (``seed + i``), autoreset, time limit and infos, bit for bit.
"""

VERSION = """
    ## Version History

    * v0: initial version; surface actuators on by default, wind, turbulence and domain
      randomization options, ``info["surfaces"]`` and the 6th output (``an_pilot_g``) added
      before the first release.
"""
