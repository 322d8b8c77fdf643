format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15878339266872607
  theta_minus: 0.26665909032962581
bezier:
  degree: 5
  coefficients:
    q31: [-0.18797409913214441, -0.20117921331400582, 0.010094067704627042, 0.043126256513398929, -0.21482823084632602, -0.27529461257777488]
    q32: [-0.27529461257777488, -0.5183872950692805, -1.2458724046985044, -0.96761681817374057, -0.5303175693246126, -0.18797409913214441]
    q41: [0.17447400711201297, -0.064955749340568275, 0, 0.5273360033464155, 0.96778374854434968, 1.1999999999999775]
    q42: [1.1999999999999775, 1.4183518202251761, 1.7999999999979506, 1.799999999999824, 0.8065879118327729, 0.17447400711201297]
properties:
  dtheta_plus: 0.35593789435764395
  step_length: 0.29999999999999999
  step_height: -0.14999999999999999
  step_duration: 0.99998981532097397
  speed: 0.30000305543482642
  max_abs_torque: 95.275684882498069
  min_normal_force_mg: 1.170922837193106
  max_friction_ratio: 0.22021090035161689
  swing_clearance_mid: 0.21400195996123922
  cost_of_transport: 0.88074585649855863
  torque_cost: 6394.0167123789333
  zero_dynamics_eigenvalue: 0.44887110838887551
  impact_friction_ratio: 0.081040773092534477
  liftoff_velocity: 0.33952823542388316
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6394.02
  max_constraint_violation: 7.22237e-06
  feasible: true
  evaluations: 885
  seconds: 0.178908
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 2.83929e-06
  constraint.eigenvalue: -0.451129
  constraint.phase_velocity: -0.932739
  constraint.torque_q31: -0.942035
  constraint.torque_q32: -0.982556
  constraint.torque_q41: -0.596558
  constraint.torque_q42: -0.998609
  constraint.normal_force: -0.971604
  constraint.friction+: -0.350578
  constraint.friction-: -0.644302
  constraint.torso: -0.829826
  constraint.contact_pull: 7.22237e-06
  constraint.reach: -0.4
  constraint.clearance: -5.79329e-07
  constraint.corner_previous_front: -6.73025e-07
  constraint.corner_current_front: -4.17267
  constraint.clearance_mid: -3.28004
  constraint.swing_descent: -10.0677
  constraint.touchdown_forward: 6.81963e-06
  constraint.impact_friction+: -0.579142
  constraint.impact_friction-: -0.41759
  constraint.liftoff: -0.296325
  constraint.speed_min: -2.15941e-06
