#!/usr/bin/env python3
"""Driving tango from a habitat-sim loop (documentation; not run here, habitat-sim is not
installable in tango's environment).

The whole per-step pipeline is one call, tango.Navigator.step: segment the view, localise
it in the map, compute the goal mask, run the TANGO controller. It takes habitat's sensor
arrays as they are:
  color_sensor  (H, W, 4) uint8 RGBA            -> image (alpha dropped)
  depth_sensor  (H, W) float32 metres, 0 = none  -> depth (NaN / inf / 0 also mean no reading)
  the sensor's hfov and resolution               -> the Navigator's camera
and returns step.velocity (REP 103: linear_m_s forward, angular_rad_s > 0 turns LEFT) and
step.displacement (v_m metres, yaw_rad > 0 turns RIGHT, per step). habitat's velocity
control turns left for a positive angular velocity about +y, so step.velocity goes in as is.
"""
import tango


def make_navigator(map_dir, goal, hfov_deg, width, height, camera_height_m, controller="tango"):
    """A Navigator on the map built from your teach run, for a habitat camera."""
    nav_map = tango.NavMap.load(map_dir)
    config = tango.NavigatorConfig(controller=controller, goal_source="no-gt")
    config.perception = nav_map.map.meta.perception  # the back-ends the map was built with
    config.camera = tango.CameraConfig(hfov_deg=hfov_deg, width=width, height=height, height_m=camera_height_m)
    return tango.Navigator(config, nav_map, goal)


def run_episode(sim, agent_id, map_dir, goal="map", max_steps=500, rate_hz=5.0):  # pragma: no cover
    import numpy as np
    import habitat_sim  # noqa: F401  (only here: the rest of tango does not need it)

    spec = sim.config.agents[agent_id].sensor_specifications[0]
    height, width = spec.resolution
    navigator = make_navigator(map_dir, goal, float(spec.hfov), width, height, float(spec.position[1]))
    vel = habitat_sim.physics.VelocityControl()
    vel.controlling_lin_vel = vel.controlling_ang_vel = True
    vel.lin_vel_is_local = vel.ang_vel_is_local = True
    agent = sim.get_agent(agent_id)
    for i in range(max_steps):
        obs = sim.get_sensor_observations()
        step = navigator.step(obs["color_sensor"], depth=obs["depth_sensor"], timestamp=i / rate_hz)
        if step.arrived:
            break
        vel.linear_velocity = np.array([0.0, 0.0, -step.velocity.linear_m_s])  # habitat: -z is forward
        vel.angular_velocity = np.array([0.0, step.velocity.angular_rad_s, 0.0])
        state = agent.state
        rigid = habitat_sim.RigidState(habitat_sim.utils.quat_to_magnum(state.rotation), state.position)
        rigid = vel.integrate_transform(step.dt_s, rigid)
        end = sim.step_filter(state.position, rigid.translation)  # slide along the navmesh
        state.position, state.rotation = end, habitat_sim.utils.quat_from_magnum(rigid.rotation)
        agent.set_state(state)


if __name__ == "__main__":
    print(__doc__)
