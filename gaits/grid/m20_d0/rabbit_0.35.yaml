format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20477549556897248
  theta_minus: 0.23819177089700214
bezier:
  degree: 5
  coefficients:
    q31: [-0.38910747616262981, -0.1370317423026432, -0.050796861869644258, 0.056433056539751808, 0.052398686379555921, 0.14623701908019998]
    q32: [0.14623701908019998, 0.18710488145281656, -0.22933695481465785, -0.80065382913844652, -0.84045167450461922, -0.38910747616262981]
    q41: [0.25482862686218954, -0.031695972346362733, 0, 0.0027820994287726317, 1.6734184142209278e-19, 0.070074169308479164]
    q42: [0.070074169308479164, 0.17437118447181238, 1.6230913402737857, 1.8, 1.3854214451836246, 0.25482862686218954]
properties:
  dtheta_plus: 0.88799199943977425
  step_length: 0.34999999999999992
  step_duration: 0.81544853060376854
  speed: 0.42921163858233385
  max_abs_torque: 19.212746493659402
  min_normal_force_mg: 0.93371940837486145
  max_friction_ratio: 0.28321968101436612
  swing_clearance_mid: 0.1904680911288627
  cost_of_transport: 0.17541544638391049
  torque_cost: 140.02084706476251
  zero_dynamics_eigenvalue: 0.72003892032515726
  impact_friction_ratio: 0.30539551701838702
  liftoff_velocity: 0.438085618413175
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 140.02
  max_constraint_violation: 1.25942e-06
  feasible: true
  evaluations: 572
  seconds: 0.276235
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.25942e-06
  constraint.eigenvalue: -0.179961
  constraint.phase_velocity: -2.48826
  constraint.torque_q31: -0.991408
  constraint.torque_q32: -0.995041
  constraint.torque_q41: -0.998923
  constraint.torque_q42: -0.983594
  constraint.normal_force: -0.733717
  constraint.friction+: -0.447943
  constraint.friction-: -0.443893
  constraint.clearance: 4.28499e-10
  constraint.clearance_mid: -2.80936
  constraint.swing_descent: -4.5359
  constraint.impact_friction+: -0.865915
  constraint.impact_friction-: -0.281758
  constraint.liftoff: -0.407168
