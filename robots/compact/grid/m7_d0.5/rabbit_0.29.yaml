format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20468286348377004
  theta_minus: 0.23483426063698948
bezier:
  degree: 5
  coefficients:
    q31: [-0.3563852987088858, -0.1164758715666922, 0.025994623857696766, -0.010616635771218401, 0.078094174744030825, 0.17939345614400232]
    q32: [0.17939345614400232, 0.16766524561610738, -0.04244803773005644, -1.0077071846487768, -0.84082166579938056, -0.3563852987088858]
    q41: [0.24181420729065461, 0.0034335393363503497, 1.5650695154122796e-16, 0.00062208011365935689, 0, 0.065430568634795822]
    q42: [0.065430568634795822, 0.2589047805026613, 1.4388104036701512, 1.8, 1.3168376225246097, 0.24181420729065461]
properties:
  dtheta_plus: 0.98150576074382623
  step_length: 0.28666666666666668
  step_duration: 0.76444673506910321
  speed: 0.37499887633211365
  max_abs_torque: 12.99461299020642
  min_normal_force_mg: 0.85279146422334096
  max_friction_ratio: 0.30852280380713171
  swing_clearance_mid: 0.14743874550504224
  cost_of_transport: 0.13464530237395872
  torque_cost: 81.086179568700501
  zero_dynamics_eigenvalue: 0.69811436009646988
  impact_friction_ratio: 0.23947954732837173
  liftoff_velocity: 0.37945105237416921
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.5 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 81.085
  max_constraint_violation: 5.95278e-06
  feasible: true
  evaluations: 606
  seconds: 0.195419
  nlopt_status: 3
  settings.step_length: 0.286667
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -5.95278e-06
  constraint.eigenvalue: -0.201886
  constraint.phase_velocity: -2.34027
  constraint.torque_q31: -0.996829
  constraint.torque_q32: -0.99523
  constraint.torque_q41: -0.998771
  constraint.torque_q42: -0.992495
  constraint.normal_force: -0.652786
  constraint.friction+: -0.260066
  constraint.friction-: -0.407
  constraint.clearance: -3.50136e-07
  constraint.clearance_mid: -2.59607
  constraint.swing_descent: -3.92652
  constraint.impact_friction+: -0.816396
  constraint.impact_friction-: -0.350607
  constraint.liftoff: -0.267097
