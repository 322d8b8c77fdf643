format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29615285279297771
  theta_minus: 0.22398950314803592
bezier:
  degree: 5
  coefficients:
    q31: [-0.80220997932931071, -0.82798795218155596, -0.51807559886791976, 0.58566306797992784, -0.028652606711672149, -0.020344155611202092]
    q32: [-0.020344155611202092, -0.22998680450653713, -0.54483410142826338, -1.4999999999999705, -1.499999999999978, -0.80220997932931071]
    q41: [0.61584882202039326, 0.48267259208597302, 3.4042915650646228e-16, 8.2577452128204254e-20, 6.8687268353577558e-20, 0.09240188646620337]
    q42: [0.09240188646620337, 0.27717782307406136, 1.7999999999999952, 1.8, 1.7765466922512567, 0.61584882202039326]
properties:
  dtheta_plus: 0.6407740367161624
  step_length: 0.40000000000000019
  step_height: 0.050000000000000003
  step_duration: 1.255663024430451
  speed: 0.31855680402903791
  max_abs_torque: 46.067161966707701
  min_normal_force_mg: 0.8763059312086896
  max_friction_ratio: 0.35567353001128255
  swing_clearance_mid: 0.21097922233252703
  cost_of_transport: 0.37809030632758944
  torque_cost: 1924.6808835373272
  zero_dynamics_eigenvalue: 0.57085281000379728
  impact_friction_ratio: 0.023016064349065949
  liftoff_velocity: 0.34471691604258553
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1924.68
  max_constraint_violation: 2.56234e-06
  feasible: true
  evaluations: 785
  seconds: 0.194245
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -2.56234e-06
  constraint.eigenvalue: -0.329147
  constraint.phase_velocity: -1.0952
  constraint.torque_q31: -0.906094
  constraint.torque_q32: -0.971601
  constraint.torque_q41: -0.927116
  constraint.torque_q42: -0.974862
  constraint.normal_force: -0.676305
  constraint.friction+: -0.126473
  constraint.friction-: -0.378294
  constraint.torso: -0.51799
  constraint.contact_pull: -0.347426
  constraint.reach: -0.10525
  constraint.clearance: -3.49093e-09
  constraint.corner_current_back: -3.17685
  constraint.corner_target_near: -3.73441
  constraint.clearance_mid: -3.21958
  constraint.swing_descent: -17.4436
  constraint.touchdown_forward: -1.00505e-08
  constraint.impact_friction+: -0.522878
  constraint.impact_friction-: -0.476858
  constraint.liftoff: -0.363997
  constraint.speed_min: -0.0618862
