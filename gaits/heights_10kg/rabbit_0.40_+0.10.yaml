format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30920297485025405
  theta_minus: 0.23181933801890098
bezier:
  degree: 5
  coefficients:
    q31: [-0.98602001521562721, -1.7747450890443539, -0.57036080245331222, 0.21504486719323029, 0.58599730312951348, -0.021268351812177982]
    q32: [-0.021268351812177982, -0.90959524963799088, 1.0674974572981226, -1.5, -1.5, -0.98602001521562721]
    q41: [0.95076812055646232, 0.95330536580426695, 2.921870964346155e-21, 0.0025318656375644816, 2.1973884305059652e-21, 0.10330941948787387]
    q42: [0.10330941948787387, 0.25769890956654695, 1.8, 1.681717088273339, 1.8, 0.95076812055646232]
properties:
  dtheta_plus: 0.34413623524118508
  step_length: 0.40000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.4522574148386431
  speed: 0.27543326404323648
  max_abs_torque: 74.86126399320662
  min_normal_force_mg: 1.1188194097474995
  max_friction_ratio: 0.26980897549271493
  swing_clearance_mid: 0.23732585099849621
  cost_of_transport: 0.76400288415158291
  torque_cost: 6972.414238568831
  zero_dynamics_eigenvalue: 0.60452789593378364
  impact_friction_ratio: 0.3800418022998982
  liftoff_velocity: 0.13229557981185608
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6972.41
  max_constraint_violation: 2.22713e-06
  feasible: true
  evaluations: 3621
  seconds: 0.99449
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.22713e-06
  constraint.eigenvalue: -0.295472
  constraint.phase_velocity: -0.912384
  constraint.torque_q31: -0.879117
  constraint.torque_q32: -0.936971
  constraint.torque_q41: -0.750923
  constraint.torque_q42: -0.990582
  constraint.normal_force: -0.918819
  constraint.friction+: -0.518988
  constraint.friction-: -0.322119
  constraint.torso: 9.54348e-13
  constraint.clearance: 2.35922e-14
  constraint.corner_current_back: -4.16488
  constraint.corner_target_near: -3.54195
  constraint.clearance_mid: -3.74652
  constraint.swing_descent: -29.7805
  constraint.impact_friction+: -0.112133
  constraint.impact_friction-: -0.822637
  constraint.liftoff: -0.312473
