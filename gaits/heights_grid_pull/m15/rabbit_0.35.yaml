format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22047927865537345
  theta_minus: 0.22202175047390924
bezier:
  degree: 5
  coefficients:
    q31: [-0.35863437372830248, -0.21686823648319575, -0.040338166227127055, 0.11930155808278207, 0.034110711084585348, 0.088202027642686365]
    q32: [0.088202027642686365, 0.058912936198257222, -0.25354672674083939, -0.66913348850880783, -0.64409648951032838, -0.35863437372830248]
    q41: [0.16405140798557966, 0.060611379481347719, 0, 0, 0, 0.15538066350216739]
    q42: [0.15538066350216739, 0.37415287668838071, 1.7999999999999987, 0.62951045124843952, 0.46853285594063387, 0.16405140798557966]
properties:
  dtheta_plus: 0.75483897532013722
  step_length: 0.34999999999999992
  step_duration: 1.1666287444807175
  speed: 0.30000975173622157
  max_abs_torque: 25.333544703069258
  min_normal_force_mg: 0.87878049557380966
  max_friction_ratio: 0.38036993462226953
  swing_clearance_mid: 0.081304939294949807
  cost_of_transport: 0.12875027849603599
  torque_cost: 470.85285718872882
  zero_dynamics_eigenvalue: 0.71846341039367767
  impact_friction_ratio: 0.14252954427486664
  liftoff_velocity: 0.33401147765799555
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 470.854
  max_constraint_violation: 3.93133e-06
  feasible: true
  evaluations: 443
  seconds: 0.111681
  nlopt_status: 3
  settings.step_length: 0.35
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 2.83941e-06
  constraint.eigenvalue: -0.181537
  constraint.phase_velocity: -0.00421319
  constraint.torque_q31: -0.971477
  constraint.torque_q32: -0.986421
  constraint.torque_q41: -0.99207
  constraint.torque_q42: -0.990071
  constraint.normal_force: -0.678784
  constraint.friction+: -0.105131
  constraint.friction-: -0.436755
  constraint.torso: -0.89704
  constraint.contact_pull: 3.93133e-06
  constraint.reach: -0.4
  constraint.clearance: 3.35126e-07
  constraint.clearance_mid: -0.626099
  constraint.swing_descent: -4.16031
  constraint.touchdown_forward: 2.70992e-06
  constraint.impact_friction+: -0.636101
  constraint.impact_friction-: -0.353894
  constraint.liftoff: -0.330874
  constraint.speed_min: -4.21707e-07
