# The stepping-stone experiment of the paper (section V). Every key is optional (defaults in
# include/rcbf/walking/experiment/experiment_config.hpp); meanings and choices: docs/experiment.md.
controller:             # shared by nominal (A), robust (B), clf and robust-clf
  eps: 0.1              # RES-CLF eps, eq. (9)
  p: 100                # CLF slack weight, eqs. (13, 18)
  p1: 100               # robust CLF slack weights, eqs. (42, 59)
  p2: 100
  gamma: 800            # CBF gain (exponential CBF h' >= -gamma h), 1/s (tuned: docs/results.md)
  gamma_b: 800          # h = gamma_b g + g', eq. (20), 1/s
  reciprocal: false     # true: reciprocal CBF of eq. (17)
  torque_limit: 150     # N m, hard model-free rows (Remark 2)
  contact_normal_min: 0.15  # QP row N >= 0.15 m g, eq. (60) (failure at 0.1: a design margin)
  contact_friction: 0.7     # QP rows |F| <= 0.7 N, eq. (61) (failure at 0.8: a design margin)
  post_impact_correction: true  # each step starts its gait at the post-impact state (y = y' = 0 after impact)
  project_velocity: true  # a moving stance foot (mujoco) projected out of the state (docs/mujoco.md); rigid: no effect
  viol_variables: false   # false: barrier/contact rows substituted into mu (n = 6); true: the VIOL variables (n = 12)
barriers:               # footstep barriers h1, h2, h3 (docs/rabbit.md section 6)
  R1: 0.5               # m, centre of circle O1 at (-R1, 0)
  clearance: 0.005      # m, apex of circles O2 and O3 above the ground
  angle2_deg: 75        # angle of O2's wall with the ground at l_min (~3 deg through (0,0): docs/rabbit.md section 6)
  inset: 0.005          # m, barrier window = stone edges shrunk by this on each side
  exit_line: true       # g3 = max(O3, l_f - x_c2): no infeasible h3 in the last mm of a descent (footstep_barriers.hpp)
terrain:
  stones: 10
  step_min: 0.35
  step_max: 0.55
  width: 0.05
load:
  min: 5                # kg, campaign draws U[min, max]
  max: 15
model: models/rabbit.yaml
rotor_inertia: false
bounds: config/bounds_15kg.yaml
gaits:                  # gait library: each step tracks the blend for the distance to the next stone's centre
  - gaits/library/rabbit_0.30.yaml
  - gaits/library/rabbit_0.35.yaml
  - gaits/library/rabbit_0.40.yaml
  - gaits/library/rabbit_0.45.yaml
  - gaits/library/rabbit_0.50.yaml
  - gaits/library/rabbit_0.55.yaml
  - gaits/library/rabbit_0.60.yaml
failure:                # may be tightened, never loosened
  normal_min: 0.1       # N >= 0.1 m g (true plant, every control sample)
  friction: 0.8         # |F/N| <= 0.8
  hip_height_min: 0.5   # m
  torso_angle_max: 0.8  # rad
  time_limit: 15        # s for the 10 steps (stall detector; the runs that succeed take 5-8 s)
  slip_max: 0.005       # m, stance-foot slip in a step (plants without a pin: mujoco)
simulation:
  control_period: 0.001 # s (1 kHz zero-order hold)
plant:                  # docs/mujoco.md: the defaults and why they are physically reasonable
  kind: rigid           # rigid (pinned foot, impact map: the paper's setting) or mujoco (--plant overrides)
  timestep: 0.0005      # s, MuJoCo step (2 per control period)
  solver: newton        # newton, cg or pgs
  solver_iterations: 100
  solver_tolerance: 1.0e-10
  integrator: euler     # euler, rk4 or implicit
  cone: elliptic        # elliptic or pyramidal
  friction: 0.9         # rubber on dry stone (the criterion |F/N| <= 0.8 above is not this)
  solref: [0.005, 1.0]  # contact time constant (s), damping ratio
  solimp: [0.9, 0.95, 0.001, 0.5, 2]
  impratio: 1           # friction impedance / normal impedance (MuJoCo's default)
  foot_radius: 0.02     # m
  touchdown_force: 15   # N, swing-foot normal force that is a touch-down (guard armed)
