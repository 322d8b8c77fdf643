format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35423098580706791
  theta_minus: 0.21869793879041535
bezier:
  degree: 5
  coefficients:
    q31: [-1.2290487813245941, -1.8445732208560148, -1.058884811672951, -0.31392356778617025, 0.30494448077787151, -0.22921445893159709]
    q32: [-0.22921445893159709, -0.925751384171285, 1.4999999976694776, -1.0374527266866047, -1.5, -1.2290487813245941]
    q41: [1.2000012, 1.4400628410507565, 0, 1.4391072648411789, 0, 0.34619040440897236]
    q42: [0.34619040440897236, 0.75238529411811195, 1.8, 1.7999999999969798, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.32618904687891842
  step_length: 0.39999999999999986
  step_height: 0.14999999999999999
  step_duration: 469802.29289087572
  speed: 8.5142198335952073e-07
  max_abs_torque: 100.77743935513654
  min_normal_force_mg: 0.79398671450600322
  max_friction_ratio: 0.33889409836012979
  swing_clearance_mid: 0.34942935409740783
  cost_of_transport: 0.96723745732288358
  torque_cost: 3708890680.0386376
  zero_dynamics_eigenvalue: 0.4518963554484845
  impact_friction_ratio: 0.31963751655401162
  liftoff_velocity: 0.064476001220657858
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14998.7
  max_constraint_violation: 0.342512
  feasible: false
  evaluations: 1190
  seconds: 0.213498
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.342512
  constraint.eigenvalue: -0.448104
  constraint.phase_velocity: -1.14972
  constraint.torque_q31: -0.688245
  constraint.torque_q32: -0.463899
  constraint.torque_q41: 0.174471
  constraint.torque_q42: -0.927956
  constraint.normal_force: -0.434675
  constraint.friction+: -0.255197
  constraint.friction-: 0.0192142
  constraint.torso: 0.0408758
  constraint.reach: -8.02357e-06
  constraint.clearance: 0.0427738
  constraint.corner_current_back: -4.25287
  constraint.corner_target_near: -1.82788
  constraint.clearance_mid: -5.98859
  constraint.swing_descent: -22.7601
  constraint.impact_friction+: -0.1718
  constraint.impact_friction-: -0.780725
  constraint.liftoff: -0.162644
  constraint.speed_min: -0.0362832
