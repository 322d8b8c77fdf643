format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38060626170915424
  theta_minus: 0.13639384045653447
bezier:
  degree: 5
  coefficients:
    q31: [-1.3024638808753151, -2.2003407903965191, -0.60844783298548688, -0.87036730317300592, 0.076560696947459081, -0.45939429874699395]
    q32: [-0.45939429874699395, -1.5008595150465613, 1.5, -1.4999999999999325, -1.4999999999951892, -1.3024638808753151]
    q41: [1.2000012, 1.763803837651654, 4.7001765551083063e-12, 1.8, 0, 0.54786224007473494]
    q42: [0.54786224007473494, 1.5040430885287277, 1.7999999999962244, 1.7999999999995471, 1.7999999999975729, 1.2000012]
properties:
  dtheta_plus: 0.12225196059818566
  step_length: 0.34999999999999992
  step_height: 0.14999999999999999
  step_duration: 489427.07967191935
  speed: 7.1512185274794683e-07
  max_abs_torque: 80.925249056363128
  min_normal_force_mg: 0.91909060517822061
  max_friction_ratio: 0.33368355083183915
  swing_clearance_mid: 0.28082725135181641
  cost_of_transport: 1.0856386619120106
  torque_cost: 5821717075.7844906
  zero_dynamics_eigenvalue: 0.37636605579472504
  impact_friction_ratio: 0.17826311646828474
  liftoff_velocity: 0.030712835631295773
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 26887.9
  max_constraint_violation: 0.551774
  feasible: false
  evaluations: 2817
  seconds: 0.497485
  nlopt_status: 3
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
  constraint.periodicity: -0.551774
  constraint.eigenvalue: -0.523634
  constraint.phase_velocity: 0.528307
  constraint.torque_q31: 0.00940352
  constraint.torque_q32: -0.590385
  constraint.torque_q41: -0.342737
  constraint.torque_q42: -0.981185
  constraint.normal_force: -0.343162
  constraint.friction+: -0.0131231
  constraint.friction-: -0.0909185
  constraint.torso: 0.0261196
  constraint.reach: -0.315977
  constraint.clearance: 0.0589778
  constraint.corner_current_back: -3.98148
  constraint.corner_target_near: -1.49937
  constraint.clearance_mid: -4.61655
  constraint.swing_descent: -24.133
  constraint.impact_friction+: -0.316744
  constraint.impact_friction-: -0.667737
  constraint.liftoff: -0.13839
  constraint.speed_min: 0.218956
