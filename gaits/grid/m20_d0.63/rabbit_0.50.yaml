format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3060565223856071
  theta_minus: 0.33248056621192051
bezier:
  degree: 5
  coefficients:
    q31: [-0.53276383051796294, -0.43090831782673056, 0.025120455640502533, -0.065511046104479373, 0.035658205383398832, 0.22374179871399374]
    q32: [0.22374179871399374, 0.2348394798128062, 0.84659078096981299, -1.0559689394149827, -0.97815119757426183, -0.53276383051796294]
    q41: [0.26563024110517436, 0.29905429404775902, 0, 2.0601292000413078e-19, 1.0640817842547588e-16, 0.02969315983631618]
    q42: [0.02969315983631618, 0.21231611185790777, 8.3679927826554971e-18, 1.8, 1.1997507444423623, 0.26563024110517436]
properties:
  dtheta_plus: 0.89577319173111958
  step_length: 0.5
  step_duration: 1.2013429023687159
  speed: 0.41620090235197488
  max_abs_torque: 44.391693703554907
  min_normal_force_mg: 0.62522290968929972
  max_friction_ratio: 0.56813413641517541
  swing_clearance_mid: 0.089160213025740842
  cost_of_transport: 0.22442101077173923
  torque_cost: 856.49232846342011
  zero_dynamics_eigenvalue: 0.56935995347591151
  impact_friction_ratio: 0.35898980872983582
  liftoff_velocity: 0.41364462958892778
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.63 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 856.483
  max_constraint_violation: 7.95312e-06
  feasible: true
  evaluations: 534
  seconds: 0.253361
  nlopt_status: 3
  settings.step_length: 0.5
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -7.95312e-06
  constraint.eigenvalue: -0.33064
  constraint.phase_velocity: -0.753191
  constraint.torque_q31: -0.91258
  constraint.torque_q32: -0.95721
  constraint.torque_q41: -0.982957
  constraint.torque_q42: -0.988277
  constraint.normal_force: -0.425215
  constraint.friction+: -0.0199192
  constraint.friction-: -0.695957
  constraint.clearance: -0.0713208
  constraint.clearance_mid: -0.783204
  constraint.swing_descent: -3.50559
  constraint.impact_friction+: -0.902592
  constraint.impact_friction-: -0.226836
  constraint.liftoff: -0.235059
