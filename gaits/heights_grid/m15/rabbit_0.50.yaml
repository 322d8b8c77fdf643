format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30602435686757817
  theta_minus: 0.3324965188782556
bezier:
  degree: 5
  coefficients:
    q31: [-0.62759683552414702, -0.5605730829363843, -0.13873091382559641, 0.15628258102771753, -0.047428701391837004, 0.13111031265243334]
    q32: [0.13111031265243334, 0.095046395029992653, 0.23823895732735414, -0.32131367070702377, -1.0566875436316994, -0.62759683552414702]
    q41: [0.26538560948917056, 0.23658031357256415, 2.2234614865425384e-21, 0, 0, 0.025013064627677453]
    q42: [0.025013064627677453, 0.16096678681188953, 0.96483734694610812, 1.0092514822213103, 1.2837807352421771, 0.26538560948917056]
properties:
  dtheta_plus: 0.90428060814164257
  step_length: 0.49999999999999994
  step_duration: 1.1165472322911087
  speed: 0.44780908996928021
  max_abs_torque: 43.094792067121993
  min_normal_force_mg: 0.64862921659957273
  max_friction_ratio: 0.49998775733578332
  swing_clearance_mid: 0.11033381401651671
  cost_of_transport: 0.1722637962678373
  torque_cost: 544.77981160211891
  zero_dynamics_eigenvalue: 0.58639815309307719
  impact_friction_ratio: 0.40200245674103741
  liftoff_velocity: 0.42869842500169986
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 544.778
  max_constraint_violation: 1.80648e-06
  feasible: true
  evaluations: 2383
  seconds: 0.415611
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.80648e-06
  constraint.eigenvalue: -0.313602
  constraint.phase_velocity: -1.78425
  constraint.torque_q31: -0.955781
  constraint.torque_q32: -0.917459
  constraint.torque_q41: -0.989916
  constraint.torque_q42: -0.96554
  constraint.normal_force: -0.448628
  constraint.friction+: -7.46083e-06
  constraint.friction-: -0.397857
  constraint.torso: -0.659627
  constraint.reach: -0.4
  constraint.clearance: -0.0559649
  constraint.clearance_mid: -1.20668
  constraint.swing_descent: -2.96101
  constraint.impact_friction+: -0.836909
  constraint.impact_friction-: -0.0909255
  constraint.liftoff: -0.28363
  constraint.speed_min: -0.492713
