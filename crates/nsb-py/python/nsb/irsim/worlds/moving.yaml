# Moving obstacles: discs and a box that IR-SIM drives back and forth
# (its `dash` behaviour between goals, `loop`), across a circle swap of 8.
world:
  height: 12
  width: 12
  step_time: 0.1
  sample_time: 0.1
  offset: [0, 0]
  collision_mode: 'stop'
  control_mode: 'auto'

robot:
  - number: 8
    distribution: {name: 'circle', radius: 5.0, center: [6, 6]}
    kinematics: {name: 'diff'}
    shape:
      - {name: 'circle', radius: 0.2}
    group_behavior: {name: 'nsb'}
    vel_min: [-1, -3]
    vel_max: [1, 3]
    goal_threshold: 0.15

obstacle:
  - kinematics: {name: 'omni'}
    shape: {name: 'circle', radius: 0.4}
    state: [2, 8.5, 0]
    goal: [[10, 8.5, 0], [2, 8.5, 0]]
    behavior: {name: 'dash', loop: true}
    vel_max: [0.5, 0.5]
  - kinematics: {name: 'omni'}
    shape: {name: 'circle', radius: 0.3}
    state: [10, 3.5, 0]
    goal: [[2, 3.5, 0], [10, 3.5, 0]]
    behavior: {name: 'dash', loop: true}
    vel_max: [0.4, 0.4]
  - kinematics: {name: 'omni'}
    shape: {name: 'rectangle', length: 0.8, width: 0.5}
    state: [3, 6, 0]
    goal: [[9, 6, 0], [3, 6, 0]]
    behavior: {name: 'dash', loop: true}
    vel_max: [0.3, 0.3]
