format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58531863335384082
  theta_minus: 0.067788947629904922
bezier:
  degree: 5
  coefficients:
    q31: [-1.3657014209532525, -2.243035306817597, -0.71788358284104925, 0.31197063213362175, 0.20712704827986791, -0.29899324971958269]
    q32: [-0.29899324971958269, -1.1530414146506855, 1.4999999613488919, -1.4999994495333115, -1.4999999999753322, -1.3657014209532525]
    q41: [0.92162312470886243, 1.1402423834938669, 0, 0, 8.7136761599965196e-07, 0.094421944209014133]
    q42: [0.094421944209014133, 0.2549635622504291, 1.8, 1.8, 1.8, 0.92162312470886243]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999979
  step_height: 0.20000000000000001
  step_duration: 653107.58098374645
  speed: 6.890135914854718e-07
  max_abs_torque: 188.65555090920265
  min_normal_force_mg: 0.34285648810367475
  max_friction_ratio: 2.0787174018761734
  swing_clearance_mid: 0.22573601535313656
  cost_of_transport: 1.9482609637960102
  torque_cost: 15455251745.721148
  zero_dynamics_eigenvalue: 0.48524408314072387
  impact_friction_ratio: 0.14482569376001705
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.36246e+10
  max_constraint_violation: 335.112
  feasible: false
  evaluations: 876
  seconds: 0.190194
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.25313
  constraint.eigenvalue: -0.414756
  constraint.phase_velocity: 335.112
  constraint.torque_q31: 0.515965
  constraint.torque_q32: -0.281479
  constraint.torque_q41: -0.550711
  constraint.torque_q42: -0.973553
  constraint.normal_force: -0.155381
  constraint.friction+: -0.58737
  constraint.friction-: 0.604039
  constraint.torso: 0.105495
  constraint.reach: -0.4
  constraint.clearance: 0.256531
  constraint.corner_current_back: -4.52011
  constraint.corner_target_near: -1.31851
  constraint.clearance_mid: -3.51472
  constraint.swing_descent: -18.2739
  constraint.impact_friction+: -0.638168
  constraint.impact_friction-: -0.351507
  constraint.liftoff: -0.167131
  constraint.speed_min: 0.999997
