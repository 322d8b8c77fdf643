format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58955019397657282
  theta_minus: 0.2788453937865718
bezier:
  degree: 5
  coefficients:
    q31: [-1.4588855377167529, -2.5791458327522787, -0.12339905204929751, 0.057542556339206054, 0.47852647242088731, -0.092901748118594862]
    q32: [-0.092901748118594862, -1.0581409074343895, 1.01405023226003, -1.4999999997654836, -1.499999999144114, -1.4588855377167529]
    q41: [1.0924945045914847, 1.5507875927764161, 2.2338620536688225e-11, 0, 0, 0.097318100921458345]
    q42: [0.097318100921458345, 0.27756760415027504, 1.8, 1.8, 1.8, 1.0924945045914847]
properties:
  dtheta_plus: 0
  step_length: 0.6000000000000002
  step_height: 0.20000000000000001
  step_duration: 868395.58776314382
  speed: 6.9092935115608984e-07
  max_abs_torque: 51.81589756219627
  min_normal_force_mg: 0.49948095728092823
  max_friction_ratio: 0.57044862221909554
  swing_clearance_mid: 0.2113875413156531
  cost_of_transport: 0.6792454628103296
  torque_cost: 2541242224.6600404
  zero_dynamics_eigenvalue: 0.34842670365185568
  impact_friction_ratio: 0.050397573768432825
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.04089e+08
  max_constraint_violation: 8.55511
  feasible: false
  evaluations: 1292
  seconds: 0.233406
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.651781
  constraint.eigenvalue: -0.551573
  constraint.phase_velocity: 8.55511
  constraint.torque_q31: -0.134712
  constraint.torque_q32: -0.799252
  constraint.torque_q41: -0.629388
  constraint.torque_q42: -0.979046
  constraint.normal_force: -0.096253
  constraint.friction+: 0.0155738
  constraint.friction-: 0.0230989
  constraint.torso: 0.108744
  constraint.reach: -0.4
  constraint.clearance: 0.189362
  constraint.corner_current_back: -4.41468
  constraint.corner_target_near: -1.37422
  constraint.clearance_mid: -3.22775
  constraint.swing_descent: -16.739
  constraint.impact_friction+: -0.5497
  constraint.impact_friction-: -0.449033
  constraint.liftoff: -0.128915
  constraint.speed_min: 0.999992
