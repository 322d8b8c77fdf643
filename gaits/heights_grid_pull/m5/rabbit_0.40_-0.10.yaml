format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2255846446328372
  theta_minus: 0.31624411056097518
bezier:
  degree: 5
  coefficients:
    q31: [-0.2703043535056483, -0.13641300349758434, -0.22607569145025344, 0.43346066668332456, -0.15248951987911366, -0.12086589240700346]
    q32: [-0.12086589240700346, -0.13399637829277242, -0.4421760296195516, -0.69585829829555479, -0.55387221351801941, -0.2703043535056483]
    q41: [0.15874834949281885, -0.039632639074186321, 8.4703294725430034e-22, 0.20903024683835433, 0.79568468130306758, 0.94352893768315393]
    q42: [0.94352893768315393, 1.0059226553502116, 1.0463700799775937, 1.6635223800140984, 0.55691456605018352, 0.15874834949281885]
properties:
  dtheta_plus: 0.71722662381918356
  step_length: 0.40000000000000008
  step_height: -0.10000000000000001
  step_duration: 1.2928484399295685
  speed: 0.30939434789571402
  max_abs_torque: 58.026606526733552
  min_normal_force_mg: 0.8849452173934732
  max_friction_ratio: 0.49999999034379372
  swing_clearance_mid: 0.11789300034807326
  cost_of_transport: 0.36271753123003814
  torque_cost: 2236.5555108907838
  zero_dynamics_eigenvalue: 0.50851502765310452
  impact_friction_ratio: 0.14760601617942071
  liftoff_velocity: 0.37442539843111533
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2236.55
  max_constraint_violation: 3.33367e-06
  feasible: true
  evaluations: 2482
  seconds: 0.609464
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -2.75002e-06
  constraint.eigenvalue: -0.391485
  constraint.phase_velocity: -0.045359
  constraint.torque_q31: -0.889818
  constraint.torque_q32: -0.982468
  constraint.torque_q41: -0.850707
  constraint.torque_q42: -0.995675
  constraint.normal_force: -0.686338
  constraint.friction+: 6.14981e-07
  constraint.friction-: -0.366708
  constraint.torso: -0.791923
  constraint.contact_pull: 3.33367e-06
  constraint.reach: -0.4
  constraint.clearance: -1.61936e-09
  constraint.corner_previous_front: -5.98287e-09
  constraint.corner_current_front: -1.9533
  constraint.clearance_mid: -1.35786
  constraint.swing_descent: -6.14624
  constraint.touchdown_forward: -1.66334e-08
  constraint.impact_friction+: -0.640664
  constraint.impact_friction-: -0.348617
  constraint.liftoff: -0.27019
  constraint.speed_min: -0.0313416
