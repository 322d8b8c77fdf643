format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20047971002666176
  theta_minus: 0.24326317988134794
bezier:
  degree: 5
  coefficients:
    q31: [-0.38488242531387795, -0.18135652538064329, -0.080024429485162751, 0.10380030571737114, 0.087517159276128978, 0.15479923216120167]
    q32: [0.15479923216120167, 0.15752443327896207, -0.19300952263907253, -0.71758677364977941, -0.71220534299482718, -0.38488242531387795]
    q41: [0.29633922369820942, 0.078699453146000325, 3.2851291332487661e-17, 2.75806603405907e-17, 2.180324393365822e-17, 0.10446168856406955]
    q42: [0.10446168856406955, 0.25794458990806818, 1.3006786584959231, 1.8, 1.1444255200706563, 0.29633922369820942]
properties:
  dtheta_plus: 0.89693255820089768
  step_length: 0.34999999999999992
  step_duration: 0.77421522388871966
  speed: 0.45207067647420285
  max_abs_torque: 14.119821526649774
  min_normal_force_mg: 0.70516922406529348
  max_friction_ratio: 0.35154921910311876
  swing_clearance_mid: 0.15938332594072652
  cost_of_transport: 0.12886201721230212
  torque_cost: 109.66185104379853
  zero_dynamics_eigenvalue: 0.67501842698041536
  impact_friction_ratio: 0.38262604551819879
  liftoff_velocity: 0.44301300895796208
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.661
  max_constraint_violation: 4.30601e-06
  feasible: true
  evaluations: 600
  seconds: 0.0929602
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -4.30601e-06
  constraint.eigenvalue: -0.224982
  constraint.phase_velocity: -3.1031
  constraint.torque_q31: -0.991139
  constraint.torque_q32: -0.995461
  constraint.torque_q41: -0.997072
  constraint.torque_q42: -0.99429
  constraint.normal_force: -0.505166
  constraint.friction+: -0.108895
  constraint.friction-: -0.265177
  constraint.torso: -0.930939
  constraint.reach: -0.4
  constraint.clearance: -5.5364e-07
  constraint.clearance_mid: -2.18767
  constraint.swing_descent: -4.42946
  constraint.impact_friction+: -0.824343
  constraint.impact_friction-: -0.109623
  constraint.liftoff: -0.382961
  constraint.speed_min: -0.506927
