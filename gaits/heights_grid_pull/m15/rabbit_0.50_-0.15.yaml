format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24240985823658692
  theta_minus: 0.45684308970217802
bezier:
  degree: 5
  coefficients:
    q31: [-0.15245888458538576, -0.30004282755345135, -0.040269370023008955, 0.4317972711193005, 0.068701056016054557, 0.046498038546273088]
    q32: [0.046498038546273088, -0.22841718141916395, -0.57992121962048737, -0.57289569804114449, -0.21788742120302096, -0.15245888458538576]
    q41: [0.019536404608999674, -0.055694602181136657, 1.2599615090407718e-20, 0.334259724633167, 0.82963422185118185, 1.0201284542232119]
    q42: [1.0201284542232119, 1.1571147900103147, 1.4271782329579852, 1.1399943861172275, 1.0971723644903359e-20, 0.019536404608999674]
properties:
  dtheta_plus: 0.58396244425212585
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 1.4771329370205604
  speed: 0.33849356917632689
  max_abs_torque: 79.837948602597947
  min_normal_force_mg: 1.0783704543053818
  max_friction_ratio: 0.50000540073128596
  swing_clearance_mid: 0.090054730431661401
  cost_of_transport: 0.40472252219010862
  torque_cost: 3830.3136282593114
  zero_dynamics_eigenvalue: 0.44453953266875962
  impact_friction_ratio: 0.20109687046584146
  liftoff_velocity: 0.3661332890613801
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3830.31
  max_constraint_violation: 6.00481e-06
  feasible: true
  evaluations: 2142
  seconds: 0.5286
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: 2.78614e-07
  constraint.eigenvalue: -0.45546
  constraint.phase_velocity: -2.90957e-05
  constraint.torque_q31: -0.884078
  constraint.torque_q32: -0.985819
  constraint.torque_q41: -0.716707
  constraint.torque_q42: -0.990948
  constraint.normal_force: -0.878833
  constraint.friction+: 6.00481e-06
  constraint.friction-: -0.490138
  constraint.torso: -0.680446
  constraint.contact_pull: 7.77597e-07
  constraint.reach: -0.223291
  constraint.clearance: 1.44438e-06
  constraint.corner_previous_front: -1.77154e-07
  constraint.corner_current_front: -1.79388
  constraint.clearance_mid: -0.801095
  constraint.swing_descent: -6.4116
  constraint.touchdown_forward: -2.79428
  constraint.impact_friction+: -0.687337
  constraint.impact_friction-: -0.293037
  constraint.liftoff: -0.228274
  constraint.speed_min: -0.128308
