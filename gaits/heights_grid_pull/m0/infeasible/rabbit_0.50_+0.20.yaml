format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53578329925249213
  theta_minus: 0.20910834813997534
bezier:
  degree: 5
  coefficients:
    q31: [-1.3614986084510501, -2.6390102147741232, -0.010735216286949376, -1.183512911719681, 0.6128154374948811, -0.21158892144006441]
    q32: [-0.21158892144006441, -1.528634755276393, 1.4999999988246768, -1.5, -1.4999999997302118, -1.3614986084510501]
    q41: [1.2000012, 1.6294236589550681, 2.4493705674810684e-12, 1.7999999999793779, 0, 0.38996512076296336]
    q42: [0.38996512076296336, 0.94831893903092479, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999989
  step_height: 0.20000000000000001
  step_duration: 744891.64739246538
  speed: 6.7123856436070628e-07
  max_abs_torque: 68.164880676802909
  min_normal_force_mg: 0.60656845133991899
  max_friction_ratio: 0.53786285283185298
  swing_clearance_mid: 0.20895905253525895
  cost_of_transport: 0.7976241269721922
  torque_cost: 4444875642.0648613
  zero_dynamics_eigenvalue: 0.35969349105578474
  impact_friction_ratio: 0.17364739348497668
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14966.8
  max_constraint_violation: 0.690657
  feasible: false
  evaluations: 323
  seconds: 0.153486
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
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
  constraint.periodicity: -0.690657
  constraint.eigenvalue: -0.540307
  constraint.phase_velocity: 2.70564e-05
  constraint.torque_q31: 0.0912966
  constraint.torque_q32: -0.491368
  constraint.torque_q41: -0.577971
  constraint.torque_q42: -0.963436
  constraint.normal_force: -0.122236
  constraint.friction+: 0.331297
  constraint.friction-: 0.00061505
  constraint.torso: 0.061029
  constraint.contact_pull: 0.6417
  constraint.reach: 0.000246279
  constraint.clearance: 0.126918
  constraint.corner_current_back: -3.76705
  constraint.corner_target_near: -2.22848
  constraint.clearance_mid: -3.17918
  constraint.swing_descent: -24.3932
  constraint.touchdown_forward: -11.6096
  constraint.impact_friction+: -0.321541
  constraint.impact_friction-: -0.663715
  constraint.liftoff: -0.168923
  constraint.speed_min: -0.175344
