# A circle swap of 12 robots (IR-SIM's usual size: radius 0.2, 1 m/s):
# each goes to the point opposite, all meeting in the middle.
world:
  height: 10
  width: 10
  step_time: 0.1
  sample_time: 0.1
  offset: [0, 0]
  collision_mode: 'stop'
  control_mode: 'auto'

robot:
  - number: 12
    distribution: {name: 'circle', radius: 4.0, center: [5, 5]}
    kinematics: {name: 'diff'}
    shape:
      - {name: 'circle', radius: 0.2}
    group_behavior: {name: 'nsb'}
    vel_min: [-1, -3]
    vel_max: [1, 3]
    arrive_mode: position
    goal_threshold: 0.15
