format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35022841683034928
  theta_minus: 0.25871529248306191
bezier:
  degree: 5
  coefficients:
    q31: [-1.1355286984415127, -1.7629481323749312, -0.57514885011885142, 0.16965491428109311, 0.25943301616823322, -0.11519497859415689]
    q32: [-0.11519497859415689, -0.7576967637615557, 1.4551651931403784, -1.5, -1.4999985, -1.1355286984415127]
    q41: [0.92583776794531947, 1.081684119187734, 1.7867101231145398e-21, 1.7867101231145398e-21, 9.1982484115896677e-22, 0.10305774687743006]
    q42: [0.10305774687743006, 0.26836145772101266, 1.8, 1.7290731850817627, 1.8, 0.92583776794531947]
properties:
  dtheta_plus: 0.46770749885596108
  step_length: 0.45000000000000001
  step_height: 0.10000000000000001
  step_duration: 1.4678080888652325
  speed: 0.3065795885808863
  max_abs_torque: 98.591448055726431
  min_normal_force_mg: 1.1712526427475634
  max_friction_ratio: 0.33521639840941903
  swing_clearance_mid: 0.29528713064644224
  cost_of_transport: 0.69940781475931124
  torque_cost: 7631.0163376708915
  zero_dynamics_eigenvalue: 0.54080616752943877
  impact_friction_ratio: 0.1542170572606025
  liftoff_velocity: 0.11456776785578293
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7631.02
  max_constraint_violation: 1.85294e-07
  feasible: true
  evaluations: 2815
  seconds: 0.454863
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: 1.85294e-07
  constraint.eigenvalue: -0.359194
  constraint.phase_velocity: -0.273831
  constraint.torque_q31: -0.784527
  constraint.torque_q32: -0.831962
  constraint.torque_q41: -0.567988
  constraint.torque_q42: -0.975991
  constraint.normal_force: -0.971253
  constraint.friction+: -0.446008
  constraint.friction-: -0.291381
  constraint.torso: -1.48013e-07
  constraint.contact_pull: -0.808479
  constraint.reach: -0.0912508
  constraint.clearance: 1.70459e-07
  constraint.corner_current_back: -4.41291
  constraint.corner_target_near: -2.34681
  constraint.clearance_mid: -4.90574
  constraint.swing_descent: -20.7627
  constraint.touchdown_forward: -8.47399
  constraint.impact_friction+: -0.341743
  constraint.impact_friction-: -0.646574
  constraint.liftoff: -0.188183
  constraint.speed_min: -0.0219275
