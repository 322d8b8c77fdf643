format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58095522126571275
  theta_minus: 0.074504125397109544
bezier:
  degree: 5
  coefficients:
    q31: [-1.369723754995424, -2.2743187149430266, -0.72347073043189281, 0.36188174544974316, 0.24566634724496406, -0.32336889381438144]
    q32: [-0.32336889381438144, -1.2512832795540001, 1.0670587992435285, -1.499999990627654, -1.5, -1.369723754995424]
    q41: [0.94794629766989946, 1.162754684826999, 2.9856950245488179e-12, 0, 0, 0.16615526863345909]
    q42: [0.16615526863345909, 0.41384063039150865, 1.7999999999999021, 1.8, 1.7999999999984626, 0.94794629766989946]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999996
  step_height: 0.20000000000000001
  step_duration: 655459.3466628202
  speed: 6.8654143432557974e-07
  max_abs_torque: 173.33425475602721
  min_normal_force_mg: 0.31502933555591672
  max_friction_ratio: 2.1044342804118559
  swing_clearance_mid: 0.20521967118146875
  cost_of_transport: 1.7592916273535217
  torque_cost: 12855879970.417107
  zero_dynamics_eigenvalue: 0.46504312013697802
  impact_friction_ratio: 0.10540837173540586
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.17455e+10
  max_constraint_violation: 295.749
  feasible: false
  evaluations: 494
  seconds: 0.119477
  nlopt_status: "stopped: nlopt roundoff-limited"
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
  constraint.periodicity: -1.17117
  constraint.eigenvalue: -0.434957
  constraint.phase_velocity: 295.749
  constraint.torque_q31: 0.253481
  constraint.torque_q32: -0.443799
  constraint.torque_q41: -0.636165
  constraint.torque_q42: -0.977585
  constraint.normal_force: -0.117019
  constraint.friction+: -0.476962
  constraint.friction-: 0.565357
  constraint.torso: 0.119149
  constraint.reach: -0.4
  constraint.clearance: 0.236983
  constraint.corner_current_back: -4.56313
  constraint.corner_target_near: -1.66084
  constraint.clearance_mid: -3.10439
  constraint.swing_descent: -19.5074
  constraint.impact_friction+: -0.602073
  constraint.impact_friction-: -0.392418
  constraint.liftoff: -0.193171
  constraint.speed_min: 0.999997
