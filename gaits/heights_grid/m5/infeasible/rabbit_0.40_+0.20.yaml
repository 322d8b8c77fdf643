format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54669498408208739
  theta_minus: 0.05118457580408986
bezier:
  degree: 5
  coefficients:
    q31: [-1.1853668697127311, -1.9292367534746571, -0.61375346344731774, 0.70192942943321135, 0.3549582487667417, -0.20430437646214783]
    q32: [-0.20430437646214783, -1.0385786969234923, 0.71986662913499599, -1.1698333889729642, -1.5, -1.1853668697127311]
    q41: [1.0537408479607315, 1.255783855680682, 0, 0, 0, 0.28737498123191935]
    q42: [0.28737498123191935, 0.66019252020591335, 1.7999999999999972, 1.7999999999999723, 1.8, 1.0537408479607315]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 597879.55988617637
  speed: 6.6903106718709625e-07
  max_abs_torque: 242.86459310412081
  min_normal_force_mg: 0.0076376666092314825
  max_friction_ratio: 98.767946992855215
  swing_clearance_mid: 0.20122440015044551
  cost_of_transport: 2.4042381353143187
  torque_cost: 21973816115.684807
  zero_dynamics_eigenvalue: 0.47716270089816248
  impact_friction_ratio: 0.06477475343803249
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.13006e+10
  max_constraint_violation: 424.905
  feasible: false
  evaluations: 1187
  seconds: 0.227265
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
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
  constraint.periodicity: -1.3079
  constraint.eigenvalue: -0.422837
  constraint.phase_velocity: 424.905
  constraint.torque_q31: 1.50826
  constraint.torque_q32: -0.0534863
  constraint.torque_q41: -0.399037
  constraint.torque_q42: -0.966266
  constraint.normal_force: 0.184973
  constraint.friction+: -0.395409
  constraint.friction-: 0.88712
  constraint.torso: -0.309088
  constraint.reach: 1.15633e-05
  constraint.clearance: 0.236758
  constraint.corner_current_back: -4.6418
  constraint.corner_target_near: -2.88933
  constraint.clearance_mid: -3.02449
  constraint.swing_descent: -25.8328
  constraint.impact_friction+: -0.434315
  constraint.impact_friction-: -0.563594
  constraint.liftoff: -0.218618
  constraint.speed_min: 0.999997
