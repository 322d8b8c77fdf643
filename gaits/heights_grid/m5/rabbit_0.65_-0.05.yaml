format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33846577068732875
  theta_minus: 0.50308661996718562
bezier:
  degree: 5
  coefficients:
    q31: [-0.70291860050237165, -0.7984261472477906, -0.13169177832201562, 0.040877174140815146, 0.041036692039157954, 0.22984120373197109]
    q32: [0.22984120373197109, 0.022096699502180656, 0.58476520780480301, -0.8138032987602849, -1.0417653275438525, -0.70291860050237165]
    q41: [0.19972450893522356, 0.28994515028363876, 0, 0, 1.472399913310992e-15, 0.017309681775566819]
    q42: [0.017309681775566819, 0.25300451666288426, 0.16741277905581056, 1.8, 1.2101904085407327, 0.19972450893522356]
properties:
  dtheta_plus: 0.9765269679181614
  step_length: 0.65000000000000013
  step_height: -0.050000000000000003
  step_duration: 1.0275297745090137
  speed: 0.63258507551335019
  max_abs_torque: 30.550351350181383
  min_normal_force_mg: 0.45879990260873543
  max_friction_ratio: 0.50001342122554859
  swing_clearance_mid: 0.12496603281094393
  cost_of_transport: 0.13493247022688434
  torque_cost: 386.45987574197687
  zero_dynamics_eigenvalue: 0.41882724980042779
  impact_friction_ratio: 0.47454502603084631
  liftoff_velocity: 0.53080871201620883
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 386.461
  max_constraint_violation: 6.19729e-06
  feasible: true
  evaluations: 646
  seconds: 0.104843
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: 1.03995e-06
  constraint.eigenvalue: -0.481173
  constraint.phase_velocity: -5.60434
  constraint.torque_q31: -0.958519
  constraint.torque_q32: -0.976117
  constraint.torque_q41: -0.998102
  constraint.torque_q42: -0.996056
  constraint.normal_force: -0.2588
  constraint.friction+: 6.19729e-06
  constraint.friction-: -0.321631
  constraint.torso: -0.452951
  constraint.reach: -0.4
  constraint.clearance: 1.62235e-06
  constraint.corner_previous_front: -0.540962
  constraint.corner_current_front: -1.65908
  constraint.clearance_mid: -1.49932
  constraint.swing_descent: -2.04773
  constraint.impact_friction+: -0.88044
  constraint.impact_friction-: -0.022997
  constraint.liftoff: -0.26312
  constraint.speed_min: -1.10861
