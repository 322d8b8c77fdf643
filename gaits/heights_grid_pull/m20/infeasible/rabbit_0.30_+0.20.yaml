format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50118057271810879
  theta_minus: -0.022116858908796444
bezier:
  degree: 5
  coefficients:
    q31: [-1.415651040443382, -2.0931559221811691, -0.43224068973733104, -0.31176935356697133, -0.053472015869994581, -0.56480770669898794]
    q32: [-0.56480770669898794, -1.3640092426361339, 0.28097918810664724, -1.4999999999814844, -1.499999999999694, -1.415651040443382]
    q41: [1.2000012, 1.5562420551769733, 0, 5.6722421898358633e-14, 3.658167518905131e-13, 0.45644196012983618]
    q42: [0.45644196012983618, 1.1013697181244255, 1.8, 1.7999999999999858, 1.7999999999987666, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999993
  step_height: 0.20000000000000001
  step_duration: 479063.71380931232
  speed: 6.2622150530777346e-07
  max_abs_torque: 86.282277396942575
  min_normal_force_mg: 0.081955452751066499
  max_friction_ratio: 0.98425383494244201
  swing_clearance_mid: 0.22151026942486074
  cost_of_transport: 1.1169665914651832
  torque_cost: 4075798804.1244669
  zero_dynamics_eigenvalue: 0.43623513421075305
  impact_friction_ratio: 0.02826947895729244
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.60442e+09
  max_constraint_violation: 73.3268
  feasible: false
  evaluations: 94
  seconds: 0.0343473
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -1.77774
  constraint.eigenvalue: -0.463765
  constraint.phase_velocity: 73.3268
  constraint.torque_q31: -0.749622
  constraint.torque_q32: -0.942248
  constraint.torque_q41: -0.443528
  constraint.torque_q42: -0.994427
  constraint.normal_force: 0.118045
  constraint.friction+: -0.0984474
  constraint.friction-: 0.0672285
  constraint.torso: -0.141439
  constraint.contact_pull: -0.0819555
  constraint.reach: -0.4
  constraint.clearance: 0.293984
  constraint.corner_current_back: -4.93874
  constraint.corner_target_near: -0.677285
  constraint.clearance_mid: -3.43021
  constraint.swing_descent: -20.9481
  constraint.touchdown_forward: 4.81346
  constraint.impact_friction+: -0.528059
  constraint.impact_friction-: -0.471542
  constraint.liftoff: -0.116545
  constraint.speed_min: 0.999998
