format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46375308984150143
  theta_minus: 0.039744533448020342
bezier:
  degree: 5
  coefficients:
    q31: [-1.2146280340748978, -2.2243463109122859, 0.048854599408666391, -0.62743643249893921, 0.24705072250811344, -0.41352085388006327]
    q32: [-0.41352085388006327, -1.5983980805843894, 1.1561943762372662, -1.3589260805321792, -1.4999999995543627, -1.2146280340748978]
    q41: [0.94429499762670566, 1.1231259526122208, 6.979174096283236e-11, 2.8799757010022058e-07, 8.504233140176759e-10, 0.34907588381608007]
    q42: [0.34907588381608007, 0.87347160536131319, 1.7999999999882257, 1.799999999831035, 1.7999999998959988, 0.94429499762670566]
properties:
  dtheta_plus: 0
  step_length: 0.35000000000000009
  step_height: 0.14999999999999999
  step_duration: 503497.62328951922
  speed: 6.9513734288025523e-07
  max_abs_torque: 65.492639208794614
  min_normal_force_mg: 0.57707132126309391
  max_friction_ratio: 0.40125933087972393
  swing_clearance_mid: 0.26282538432199221
  cost_of_transport: 0.89026090181621531
  torque_cost: 2731282719.1981063
  zero_dynamics_eigenvalue: 0.52593306890227043
  impact_friction_ratio: 0.096427814247911678
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9.082e+08
  max_constraint_violation: 11.1345
  feasible: false
  evaluations: 1182
  seconds: 0.219481
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -1.00071
  constraint.eigenvalue: -0.374067
  constraint.phase_velocity: 11.1345
  constraint.torque_q31: 0.00105281
  constraint.torque_q32: -0.759604
  constraint.torque_q41: -0.708615
  constraint.torque_q42: -0.974978
  constraint.normal_force: -0.050738
  constraint.friction+: 0.00084336
  constraint.friction-: -0.0660834
  constraint.torso: -0.000552465
  constraint.reach: -0.149972
  constraint.clearance: 0.137474
  constraint.corner_current_back: -4.61525
  constraint.corner_target_near: -1.66195
  constraint.clearance_mid: -4.25651
  constraint.swing_descent: -29.6049
  constraint.impact_friction+: -0.401709
  constraint.impact_friction-: -0.593674
  constraint.liftoff: -0.27407
  constraint.speed_min: 0.999996
