format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33589151518912735
  theta_minus: 0.37056901076885751
bezier:
  degree: 5
  coefficients:
    q31: [-0.96730544111296601, -0.98527729912085615, -0.50891624564906657, 0.020075236132886972, -0.2569916946301905, -0.11481532736095151]
    q32: [-0.11481532736095151, -0.17421906124432107, 0.15303149331082774, -0.81444357138697165, -1.3371689364348029, -0.96730544111296601]
    q41: [0.32039920445347458, 0.41892668234236441, 2.1731689052993143e-17, 1.1163047211864424e-17, 9.0974726666900874e-17, 0.028340028865415364]
    q42: [0.028340028865415364, 0.16180512123409077, 0, 1.8, 1.3005423522895176, 0.32039920445347458]
properties:
  dtheta_plus: 1.0406865956231033
  step_length: 0.55000000000000004
  step_duration: 0.99299906189416454
  speed: 0.55387766323853782
  max_abs_torque: 36.212855844960551
  min_normal_force_mg: 0.62990984399084604
  max_friction_ratio: 0.59998102614418269
  swing_clearance_mid: 0.092273810901159103
  cost_of_transport: 0.16032372211538162
  torque_cost: 509.79859557660933
  zero_dynamics_eigenvalue: 0.50139644275909345
  impact_friction_ratio: 0.42654629336882904
  liftoff_velocity: 0.48272456115012174
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 509.796
  max_constraint_violation: 3.1154e-06
  feasible: true
  evaluations: 597
  seconds: 0.287015
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -3.1154e-06
  constraint.eigenvalue: -0.398604
  constraint.phase_velocity: -4.12904
  constraint.torque_q31: -0.941717
  constraint.torque_q32: -0.94195
  constraint.torque_q41: -0.984682
  constraint.torque_q42: -0.996531
  constraint.normal_force: -0.429909
  constraint.friction+: -1.14547e-05
  constraint.friction-: -0.412873
  constraint.clearance: -0.0836033
  constraint.clearance_mid: -0.845476
  constraint.swing_descent: -3.59432
  constraint.impact_friction+: -0.944236
  constraint.impact_friction-: -0.159546
  constraint.liftoff: -0.297443
