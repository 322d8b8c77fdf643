format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43938706275840383
  theta_minus: 0.065279981768787576
bezier:
  degree: 5
  coefficients:
    q31: [-1.1817664919106814, -2.1206570939186324, -0.19310342935463906, -0.25778907243968369, 0.27095627229251906, -0.35716719630208271]
    q32: [-0.35716719630208271, -1.4437470037896398, 1.4999999987345771, -1.4999999974786642, -1.4999999999981644, -1.1817664919106814]
    q41: [0.99989990401683371, 1.2277602339253109, 0, 0, 0, 0.360035401854019]
    q42: [0.360035401854019, 0.89053867545825915, 1.8, 1.8, 1.8, 0.99989990401683371]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.14999999999999999
  step_duration: 504667.04452719068
  speed: 6.9352656131510579e-07
  max_abs_torque: 70.081261520413449
  min_normal_force_mg: 0.63951631232375461
  max_friction_ratio: 0.50536435252496281
  swing_clearance_mid: 0.27804550811332729
  cost_of_transport: 1.2665922443275353
  torque_cost: 4791202548.2543612
  zero_dynamics_eigenvalue: 0.52924186851176658
  impact_friction_ratio: 0.15505228689956316
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.16577e+09
  max_constraint_violation: 76.6376
  feasible: false
  evaluations: 743
  seconds: 0.184585
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -1.0548
  constraint.eigenvalue: -0.370758
  constraint.phase_velocity: 76.6376
  constraint.torque_q31: -0.751556
  constraint.torque_q32: -0.855948
  constraint.torque_q41: -0.667202
  constraint.torque_q42: -0.990571
  constraint.normal_force: -0.440351
  constraint.friction+: -0.496757
  constraint.friction-: 2.43977e-05
  constraint.torso: -0.062214
  constraint.reach: 2.72605e-07
  constraint.clearance: 0.137853
  constraint.corner_current_back: -4.72556
  constraint.corner_target_near: -2.23117
  constraint.clearance_mid: -4.56091
  constraint.swing_descent: -29.644
  constraint.impact_friction+: -0.340875
  constraint.impact_friction-: -0.647317
  constraint.liftoff: -0.223454
  constraint.speed_min: 0.999997
