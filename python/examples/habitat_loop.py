#!/usr/bin/env python3
"""Calling the TANGO controller from a habitat-sim loop (documentation; not run here,
habitat-sim is not installable in tango's environment).

What tango needs per step, from any simulator or robot:
  depth       (H, W) float32, planar metres, 0 = no hit   -> habitat "depth" sensor
  traversable (H, W) bool/uint8, floor pixels              -> e.g. semantic sensor ids of floor/rug
  goal_mask   (H, W) float32 path length per pixel, >= 99 unknown
              -> tango.topomap.TopologicalGoalSource (the map built from your teach run),
                 or your own costs
The controller returns tango.Command(v_m, yaw_rad) with yaw_rad > 0 = turn RIGHT; habitat's
velocity control turns left for positive angular velocity about +y, hence the sign below.
Arrays are passed without copies when C-contiguous (habitat's sensor arrays are).
"""
import numpy as np

import tango
from tango import control, perception, topomap


def make_controller(hfov_deg, width, height, camera_height_m):
    camera = tango.CameraConfig(hfov_deg=hfov_deg, width=width, height=height, height_m=camera_height_m)
    config = control.TangoControllerConfig()
    config.bev.camera_height_m = camera_height_m
    return camera, control.TangoController(config, camera)


def run_episode(sim, agent_id, map_dir, goal_node, floor_ids, max_steps=500):  # pragma: no cover
    import habitat_sim  # noqa: F401  (only here: the rest of tango does not need it)

    spec = sim.config.agents[agent_id].sensor_specifications[0]
    height, width = spec.resolution
    camera, controller = make_controller(float(spec.hfov), width, height, float(spec.position[1]))
    tmap = topomap.load_map(map_dir)
    config = tmap.meta.perception  # the back-ends the map was built with
    segmenter = perception.Segmenter(config, camera)
    matcher = perception.SegmentMatcher(config, camera)
    goal_source = topomap.TopologicalGoalSource(tmap, matcher, goal_node)
    vel = habitat_sim.physics.VelocityControl()
    vel.controlling_lin_vel = vel.controlling_ang_vel = True
    vel.lin_vel_is_local = vel.ang_vel_is_local = True
    agent = sim.get_agent(agent_id)
    for _ in range(max_steps):
        obs = sim.get_sensor_observations()
        rgb = np.ascontiguousarray(obs["color_sensor"][:, :, :3])
        depth = obs["depth_sensor"].astype(np.float32, copy=False)
        traversable = np.isin(obs["semantic_sensor"], floor_ids)
        frame = tango.Observation(rgb, depth=depth)
        segments = segmenter.segment(frame)
        mask = goal_source.step(frame, segments)
        out = controller.step(depth, traversable, mask.costs, segments=mask.segment_array())
        # tango: v_m metres and yaw_rad radians per step, yaw > 0 = right; habitat: +y = left.
        vel.linear_velocity = np.array([0.0, 0.0, -out.command.v_m])
        vel.angular_velocity = np.array([0.0, -out.command.yaw_rad, 0.0])
        state = agent.state
        rigid = habitat_sim.RigidState(habitat_sim.utils.quat_to_magnum(state.rotation), state.position)
        rigid = vel.integrate_transform(1.0, rigid)
        end = sim.step_filter(state.position, rigid.translation)  # slide along the navmesh
        state.position, state.rotation = end, habitat_sim.utils.quat_from_magnum(rigid.rotation)
        agent.set_state(state)


if __name__ == "__main__":
    print(__doc__)
