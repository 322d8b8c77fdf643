format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.083345323886472047
  theta_minus: 0.3471499077551311
bezier:
  degree: 5
  coefficients:
    q31: [-0.019746858267263218, 0.17438924517149257, -0.052189835017095447, 0.20089061072201531, 0.026873994548720435, -0.062868236894867341]
    q32: [-0.062868236894867341, -0.20848340528095438, -0.93353974154783126, -0.39514293329805278, -0.23389111471329904, -0.019746858267263218]
    q41: [0.13137358577063765, -0.12455504455032188, 0, 0.26355825855296527, 0.74772672291619435, 1.0786068063090521]
    q42: [1.0786068063090521, 1.467071203388741, 1.7999999999999998, 1.5636127105107431, 0.86837834086228394, 0.13137358577063765]
properties:
  dtheta_plus: 0.54373612706338781
  step_length: 0.29999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.67241433199105138
  speed: 0.446153488596362
  max_abs_torque: 15.992361764219019
  min_normal_force_mg: 0.19960101187823531
  max_friction_ratio: 0.20110483444579808
  swing_clearance_mid: 0.20109930577428098
  cost_of_transport: 0.31541953214230123
  torque_cost: 223.10295820043322
  zero_dynamics_eigenvalue: 0.25113534942124682
  impact_friction_ratio: 0.13617440613478668
  liftoff_velocity: 0.65339095784712797
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 223.103
  max_constraint_violation: 4.40156e-06
  feasible: true
  evaluations: 4964
  seconds: 0.799593
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: -6.22546e-07
  constraint.eigenvalue: -0.648865
  constraint.phase_velocity: -2.4242
  constraint.torque_q31: -0.996967
  constraint.torque_q32: -0.992398
  constraint.torque_q41: -0.991199
  constraint.torque_q42: -0.988633
  constraint.normal_force: 4.40156e-06
  constraint.friction+: -0.0932553
  constraint.friction-: -0.0771875
  constraint.torso: -0.779154
  constraint.reach: -0.4
  constraint.clearance: -8.5043e-07
  constraint.corner_previous_front: -0.161971
  constraint.corner_current_front: -3.00503
  constraint.clearance_mid: -3.02199
  constraint.swing_descent: -9.88723
  constraint.impact_friction+: -0.630357
  constraint.impact_friction-: -0.360499
  constraint.liftoff: -0.407871
  constraint.speed_min: -0.487179
