format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30398852770003959
  theta_minus: 0.58987815496494711
bezier:
  degree: 5
  coefficients:
    q31: [-0.12531798283956772, -0.37414524710697961, -0.048565825488658572, 0.83183098887128593, 0.37755546580319521, 0.37648570503304923]
    q32: [0.37648570503304923, 0.048269361434713387, -0.60221008820121802, -0.45066995920674285, -0.11652226168288232, -0.12531798283956772]
    q41: [0.0082211714241249775, -0.036275840612778221, 3.4468867020797841e-15, 0.13091855208829795, 0.71100563509663539, 0.79234716100886426]
    q42: [0.79234716100886426, 0.78524335295272629, 1.7999999999999965, 1.8, 2.0561236296112252e-14, 0.0082211714241249775]
properties:
  dtheta_plus: 0.76797052176668823
  step_length: 0.65000000000000013
  step_height: -0.14999999999999999
  step_duration: 1.6090023817290369
  speed: 0.40397702786586864
  max_abs_torque: 78.254872078827844
  min_normal_force_mg: 1.0257091778268801
  max_friction_ratio: 0.49999896549538003
  swing_clearance_mid: 0.14931532222964383
  cost_of_transport: 0.27409262837990223
  torque_cost: 2942.1962144242175
  zero_dynamics_eigenvalue: 0.47783984936935975
  impact_friction_ratio: 0.2895034398202313
  liftoff_velocity: 0.38852992527626684
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2942.19
  max_constraint_violation: 8.32906e-06
  feasible: true
  evaluations: 1150
  seconds: 0.304362
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -8.12193e-07
  constraint.eigenvalue: -0.42216
  constraint.phase_velocity: -0.0914155
  constraint.torque_q31: -0.84169
  constraint.torque_q32: -0.990112
  constraint.torque_q41: -0.72827
  constraint.torque_q42: -0.975283
  constraint.normal_force: -0.826005
  constraint.friction+: -1.19421e-06
  constraint.friction-: -0.380638
  constraint.torso: -0.443559
  constraint.contact_pull: 8.32906e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0293307
  constraint.corner_previous_front: -2.58933e-07
  constraint.corner_current_front: -2.68051
  constraint.clearance_mid: -1.98631
  constraint.swing_descent: -5.48971
  constraint.touchdown_forward: 9.3268e-09
  constraint.impact_friction+: -0.758363
  constraint.impact_friction-: -0.202194
  constraint.liftoff: -0.21473
  constraint.speed_min: -0.346612
