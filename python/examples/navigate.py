#!/usr/bin/env python3
"""Teach and repeat with TANGO from Python, in tango's own simulator.

Generates a house and one episode, renders its teach run, builds the object-level
topological map from it, then drives the robot from the episode's start to the goal:
each step it renders the robot camera, segments the view, localises it in the map to
get the goal mask (path lengths per segment), and lets the TANGO controller pick the
command. Saves the top-down picture with the driven trajectory.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/navigate.py --out navigate.png
"""
import argparse

import numpy as np

import tango
from tango import control, perception, sim, topomap


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=3, help="house seed")
    ap.add_argument("--perception", default="gt", help="back-ends: gt | classical | dnn")
    ap.add_argument("--difficulty", default="easy", choices=["easy", "hard", "full"])
    ap.add_argument("--max-steps", type=int, default=300)
    ap.add_argument("--out", default="navigate.png", help="top-down picture (PNG)")
    args = ap.parse_args()

    # The world: a procedural house, its navmesh and renderer, one episode.
    house = sim.HouseConfig(min_rooms=3, max_rooms=4)
    scene = sim.generate_house(args.seed, house)
    navmesh = sim.NavMesh.build(scene)
    renderer = sim.Renderer(scene)
    ref = sim.SceneRef(house_seed=args.seed)
    ref.house = house
    episode = sim.generate_episodes(scene, navmesh, renderer, ref, f"house{args.seed}", 1, args.seed)[0]
    print(f"{episode}: goal {episode.goal_category}, {len(episode.teach_poses)} teach poses")

    # The map from the teach images.
    teach = sim.render_teach_run(renderer, episode)
    config = perception.perception_preset(args.perception)
    teach_cam, robot_cam = episode.teach_camera, episode.robot_camera
    meta = topomap.MapMetadata()
    meta.camera, meta.perception = teach_cam, config
    tmap = topomap.build_map(teach, perception.Segmenter(config, teach_cam, scene),
                             perception.SegmentMatcher(config, teach_cam, scene), topomap.MapBuildConfig(), meta)
    goal_image = tmap.image_count - 1
    goal = topomap.select_goal_node(tmap, goal_image, teach[goal_image].instances == episode.goal_instance_id)
    print(f"map: {tmap.image_count} images, {tmap.graph.node_count} nodes, goal node {goal.node}")

    # Query-time perception sees the robot camera.
    segmenter = perception.Segmenter(config, robot_cam, scene)
    matcher = perception.SegmentMatcher(config, robot_cam, scene)
    depth_source = perception.DepthSource(config, robot_cam, scene)
    traversability = perception.Traversability(config, robot_cam, scene)
    start = episode.start(sim.parse_difficulty(args.difficulty))
    goal_source = topomap.TopologicalGoalSource(tmap, matcher, goal.node, start_image=start.index)
    controller = control.TangoController(control.TangoControllerConfig(), robot_cam)

    agent = sim.Agent(navmesh, episode.teach_poses[start.index])
    positions = [agent.pose.position]
    for step in range(args.max_steps):
        if sim.reached_goal(navmesh, agent.pose.position, episode):
            break
        obs = renderer.render(agent.pose, robot_cam)
        segments = segmenter.segment(obs)
        mask = goal_source.step(obs, segments)
        depth = depth_source.depth(obs)
        out = controller.step(depth, traversability.traversable(obs, segments, depth), mask.costs,
                              segments=mask.segment_array())
        agent.apply(out.command)
        positions.append(agent.pose.position)
    distance = sim.geodesic_to_goal(navmesh, agent.pose.position, episode)
    print(f"{'reached' if distance <= episode.success_distance_m else 'did not reach'} the goal after "
          f"{len(positions) - 1} steps ({distance:.2f} m left)")

    # Top-down picture with the driven trajectory in blue.
    options = sim.TopDownOptions()
    picture = sim.draw_top_down_map(scene, navmesh, renderer, episode, options).copy()
    frame = sim.TopDownFrame.around(scene, options.margin_m, options.metres_per_pixel)
    for p in positions:
        r, c = frame.to_pixel(p)
        if 0 <= r < picture.shape[0] and 0 <= c < picture.shape[1]:
            picture[max(r - 1, 0):r + 2, max(c - 1, 0):c + 2] = (40, 90, 255)
    tango.write_image(args.out, picture)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
