format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.65762801138644633
  theta_minus: 0.06418203860121649
bezier:
  degree: 5
  coefficients:
    q31: [-0.8924653584495682, -2.8389224943374578, 0.13315112276465987, -0.50071957955706459, 0.7632790551676768, 0.032016102412167624]
    q32: [0.032016102412167624, -2.1582298429173106, 0.92049238057940042, -1.0490178366474554, -1.4334401729431221, -0.8924653584495682]
    q41: [0.80702266621585783, 1.2544238786124999, 0.32523555399734083, 0.00012610986124444973, 4.2774821878976965e-11, 0.40167984446771193]
    q42: [0.40167984446771193, 1.3691956788704736, 1.8, 1.8, 1.8, 0.80702266621585783]
properties:
  dtheta_plus: 0
  step_length: 0.5
  step_height: 0.20000000000000001
  step_duration: 721810.04998766107
  speed: 6.9270301793186064e-07
  max_abs_torque: 90.861468987693229
  min_normal_force_mg: 0.28744355690644813
  max_friction_ratio: 1.3391605679403804
  swing_clearance_mid: 0.22482934687356187
  cost_of_transport: 1.1778852586942283
  torque_cost: 5753246970.7523365
  zero_dynamics_eigenvalue: 0.46170205673787273
  impact_friction_ratio: 0.098859350417328323
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 470036
  max_constraint_violation: 331.317
  feasible: false
  evaluations: 1385
  seconds: 0.290408
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -0.800321
  constraint.eigenvalue: -0.438298
  constraint.phase_velocity: -9.77172
  constraint.torque_q31: 331.317
  constraint.torque_q32: 104.26
  constraint.torque_q41: 63.781
  constraint.torque_q42: 9.32001
  constraint.normal_force: 17.6302
  constraint.friction+: 16.3209
  constraint.friction-: 5.5933
  constraint.torso: -0.145047
  constraint.reach: 2.06939e-06
  constraint.clearance: 0.0139762
  constraint.corner_current_back: -4.74601
  constraint.corner_target_near: -2.44
  constraint.clearance_mid: -3.49659
  constraint.swing_descent: -32.6756
  constraint.impact_friction+: -0.595954
  constraint.impact_friction-: -0.399195
  constraint.liftoff: -0.272015
  constraint.speed_min: -3.54985
