# Lidar only: each robot avoids what its own 2-D lidar returns (the nearest
# return of each of 8 sectors), not IR-SIM's objects.
world:
  height: 10
  width: 10
  step_time: 0.1
  sample_time: 0.1
  offset: [0, 0]
  collision_mode: 'stop'
  control_mode: 'auto'

robot:
  - number: 4
    distribution: {name: 'circle', radius: 4.0, center: [5, 5]}
    kinematics: {name: 'diff'}
    shape:
      - {name: 'circle', radius: 0.2}
    group_behavior: {name: 'nsb', sensing: 'lidar'}
    vel_min: [-1, -3]
    vel_max: [1, 3]
    goal_threshold: 0.15
    sensors:
      - name: 'lidar2d'
        range_min: 0
        range_max: 3
        angle_range: 6.2832
        number: 180

obstacle:
  - shape: {name: 'circle', radius: 0.6}
    state: [5, 5, 0]
  - shape: {name: 'rectangle', length: 1.0, width: 0.5}
    state: [2.4, 7.6, 0.4]
  - shape: {name: 'linestring', vertices: [[6.4, 3.0], [7.2, 3.8]]}
    state: [0, 0, 0]  # vertices in world coordinates
