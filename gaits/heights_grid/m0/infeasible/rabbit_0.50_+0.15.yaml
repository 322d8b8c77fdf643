format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42389181260697939
  theta_minus: 0.28664184095345119
bezier:
  degree: 5
  coefficients:
    q31: [-1.2980228036809955, -2.119321761624601, -0.45734982125479073, -0.090733966090050494, 0.45063990599693698, -0.13921399298815326]
    q32: [-0.13921399298815326, -0.96992364282917964, 1.4226529071723508, -1.2455314321016275, -1.4203707007958684, -1.2980228036809955]
    q41: [1.1548770290797543, 1.4597326678294034, 3.7253682153015614e-13, 0.93906557999817208, 0.00071839227286704763, 0.25832671481493069]
    q42: [0.25832671481493069, 0.58884337870876702, 1.7999999999997609, 1.7999999999995928, 1.7999999999995384, 1.1548770290797543]
properties:
  dtheta_plus: 0.43215395398100181
  step_length: 0.50000000000000033
  step_height: 0.14999999999999999
  step_duration: 547111.55419873795
  speed: 9.1389040527989947e-07
  max_abs_torque: 79.288532413216345
  min_normal_force_mg: 0.69755319319992615
  max_friction_ratio: 0.36978531183233748
  swing_clearance_mid: 0.27246993946429832
  cost_of_transport: 0.72797414593473708
  torque_cost: 2277844540.6381354
  zero_dynamics_eigenvalue: 0.40860007719439634
  impact_friction_ratio: 0.17712030108321258
  liftoff_velocity: 0.083568321618694777
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9155.4
  max_constraint_violation: 0.332172
  feasible: false
  evaluations: 2815
  seconds: 0.51149
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -0.332172
  constraint.eigenvalue: -0.4914
  constraint.phase_velocity: -0.652846
  constraint.torque_q31: -0.656113
  constraint.torque_q32: -0.70209
  constraint.torque_q41: -0.400483
  constraint.torque_q42: -0.956797
  constraint.normal_force: -0.415861
  constraint.friction+: -0.0853698
  constraint.friction-: -0.0086635
  constraint.torso: 0.00295525
  constraint.reach: -0.205348
  constraint.clearance: 0.0460051
  constraint.corner_current_back: -4.38612
  constraint.corner_target_near: -2.01871
  constraint.clearance_mid: -4.4494
  constraint.swing_descent: -18.9915
  constraint.impact_friction+: -0.317931
  constraint.impact_friction-: -0.666743
  constraint.liftoff: -0.151438
  constraint.speed_min: -0.270447
