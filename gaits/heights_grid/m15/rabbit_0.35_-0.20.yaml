format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.080115041570362366
  theta_minus: 0.4473986530732118
bezier:
  degree: 5
  coefficients:
    q31: [-0.0021912357246608727, 0.17150198866820124, -0.039882338643492686, 0.32578792692059894, 0.075004040523672794, -0.016372280498439806]
    q32: [-0.016372280498439806, -0.21195103580847474, -0.83170524978845772, -0.26271403617138911, -0.22536005409960391, -0.0021912357246608727]
    q41: [0.1121949888248171, -0.18931592158279936, 4.6545284323513906e-17, 0.30896270790702668, 0.86330282606988873, 1.1955844676595235]
    q42: [1.1955844676595235, 1.6159817778254073, 1.8, 1.8, 1.0378577210155999, 0.1121949888248171]
properties:
  dtheta_plus: 0.50326379228978524
  step_length: 0.35000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.72690203169793011
  speed: 0.48149542130519918
  max_abs_torque: 27.287231016439591
  min_normal_force_mg: 0.19899261142089114
  max_friction_ratio: 0.24442846025403434
  swing_clearance_mid: 0.2454208266063494
  cost_of_transport: 0.42432818693376084
  torque_cost: 374.98696577022275
  zero_dynamics_eigenvalue: 0.20790897074372547
  impact_friction_ratio: 0.13250071697752605
  liftoff_velocity: 0.60397057557530431
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 374.986
  max_constraint_violation: 7.4662e-06
  feasible: true
  evaluations: 2975
  seconds: 0.48595
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: -3.00099e-06
  constraint.eigenvalue: -0.692091
  constraint.phase_velocity: -2.81375
  constraint.torque_q31: -0.992388
  constraint.torque_q32: -0.989806
  constraint.torque_q41: -0.986928
  constraint.torque_q42: -0.966907
  constraint.normal_force: 7.4662e-06
  constraint.friction+: -0.109406
  constraint.friction-: -0.0511127
  constraint.torso: -0.743506
  constraint.reach: -0.4
  constraint.clearance: -1.10383e-06
  constraint.corner_previous_front: -0.180601
  constraint.corner_current_front: -3.32234
  constraint.clearance_mid: -3.90842
  constraint.swing_descent: -8.94888
  constraint.impact_friction+: -0.627021
  constraint.impact_friction-: -0.364315
  constraint.liftoff: -0.305819
  constraint.speed_min: -0.604988
