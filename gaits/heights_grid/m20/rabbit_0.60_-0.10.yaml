format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22658516262239337
  theta_minus: 0.55543734742755069
bezier:
  degree: 5
  coefficients:
    q31: [-0.25429859163875779, -0.018162119575847624, 0.081135646522045621, 0.10466369966384829, 0.34449491266956778, 0.51929138677622055]
    q32: [0.51929138677622055, 0.41745176764115532, -0.0019762239626913421, -0.88217726546581332, -0.71654238652972269, -0.25429859163875779]
    q41: [0.13263107613490296, -0.040898136880968716, 0, 3.6797678797348171e-17, 0, 0.14949613940483444]
    q42: [0.14949613940483444, 0.56834721272322708, 1.4273651988167422, 1.8, 1.3000652851706007, 0.13263107613490296]
properties:
  dtheta_plus: 1.2036630886779427
  step_length: 0.59999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.70714800261408617
  speed: 0.84847867459429094
  max_abs_torque: 27.501846478535501
  min_normal_force_mg: 0.32707396561860624
  max_friction_ratio: 0.50002741742061507
  swing_clearance_mid: 0.20124365078042861
  cost_of_transport: 0.17783835999448064
  torque_cost: 121.04793691244579
  zero_dynamics_eigenvalue: 0.3842604350588249
  impact_friction_ratio: 0.31597453013903726
  liftoff_velocity: 0.70322493796191166
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 121.048
  max_constraint_violation: 8.99243e-06
  feasible: true
  evaluations: 4812
  seconds: 0.770642
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 6.48693e-07
  constraint.eigenvalue: -0.51574
  constraint.phase_velocity: -14.0371
  constraint.torque_q31: -0.994831
  constraint.torque_q32: -0.99232
  constraint.torque_q41: -0.999474
  constraint.torque_q42: -0.966384
  constraint.normal_force: -0.127074
  constraint.friction+: 8.99243e-06
  constraint.friction-: -0.327083
  constraint.torso: -0.902935
  constraint.reach: -0.4
  constraint.clearance: 9.79656e-07
  constraint.corner_previous_front: -0.248567
  constraint.corner_current_front: -3.06136
  constraint.clearance_mid: -3.02487
  constraint.swing_descent: -2.91663
  constraint.impact_friction+: -0.778058
  constraint.impact_friction-: -0.175474
  constraint.liftoff: -0.292438
  constraint.speed_min: -1.82826
