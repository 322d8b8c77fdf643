format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3775505809316454
  theta_minus: 0.39405302914535018
bezier:
  degree: 5
  coefficients:
    q31: [-0.87022188901792719, -1.0808366980721364, -0.26218002944724889, 0.19581391621751654, -0.18895201331044126, 0.00077341803583580448]
    q32: [0.00077341803583580448, -0.13815493456640746, 0.10362823762288705, -0.22088707739767827, -1.1632008640528479, -0.87022188901792719]
    q41: [0.23395203193529801, 0.52834970732941411, 2.0328790734103208e-20, 4.3706900078321897e-19, 0.052420451482458975, 0.035168637981763153]
    q42: [0.035168637981763153, 0.14011182880088038, 1.6213128184456582, 1.0997774827757316, 0.98608031659252027, 0.23395203193529801]
properties:
  dtheta_plus: 0.91144444388370116
  step_length: 0.60000000000000009
  step_duration: 1.2070700520616717
  speed: 0.49707139943966139
  max_abs_torque: 62.675370327442522
  min_normal_force_mg: 0.52190183417432745
  max_friction_ratio: 0.50000009836938353
  swing_clearance_mid: 0.1744865313666
  cost_of_transport: 0.15649892249321162
  torque_cost: 983.39294772270534
  zero_dynamics_eigenvalue: 0.5056465036327632
  impact_friction_ratio: 0.47188928273432923
  liftoff_velocity: 0.43364585759284457
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 983.387
  max_constraint_violation: 4.60698e-06
  feasible: true
  evaluations: 2244
  seconds: 0.535079
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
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
  constraint.periodicity: -4.60698e-06
  constraint.eigenvalue: -0.394353
  constraint.phase_velocity: -2.28138
  constraint.torque_q31: -0.901899
  constraint.torque_q32: -0.825411
  constraint.torque_q41: -0.995435
  constraint.torque_q42: -0.992272
  constraint.normal_force: -0.321899
  constraint.friction+: 3.42203e-07
  constraint.friction-: -0.328711
  constraint.torso: -0.283902
  constraint.clearance: -0.000145184
  constraint.clearance_mid: -2.48973
  constraint.swing_descent: -2.09355
  constraint.impact_friction+: -0.878943
  constraint.impact_friction-: -0.0254223
  constraint.liftoff: -0.254692
  constraint.speed_min: -0.656953
