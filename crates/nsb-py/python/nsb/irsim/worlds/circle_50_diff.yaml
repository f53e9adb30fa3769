# IR-SIM's 50-robot circle (its usage/11collision_avoidance "large" world:
# world 50 × 50, Δt 0.1, diff robots of radius 0.2 on a circle of radius 20
# around [25, 25], goal threshold 0.15), driven by nsb.
world:
  height: 50
  width: 50
  step_time: 0.1
  sample_time: 0.1
  offset: [0, 0]
  collision_mode: 'stop'
  control_mode: 'auto'

robot:
  - number: 50
    distribution: {name: 'circle', radius: 20.0, center: [25, 25]}
    kinematics: {name: 'diff'}
    shape:
      - {name: 'circle', radius: 0.2}
    group_behavior: {name: 'nsb', max_speed: 1.0}
    vel_min: [-3, -3.0]
    vel_max: [3, 3.0]
    arrive_mode: position
    goal_threshold: 0.15
