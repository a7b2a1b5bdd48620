#!/usr/bin/env python3
"""Teach and repeat with TANGO from Python, in tango's own simulator.

Generates a house and one episode, renders its teach run, builds the object-level
topological map from it, then drives the robot from the episode's start to the goal with
a tango.Navigator: each step it renders the robot camera and hands the frame to the
Navigator, which segments it, localises it in the map, computes the goal mask and lets
the TANGO controller pick the command. Saves the top-down picture with the driven
trajectory.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/navigate.py --out navigate.png
"""
import argparse

import tango
from tango import perception, sim, topomap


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

    # The map from the teach images (the Navigator extracts its features once).
    teach = sim.render_teach_run(renderer, episode)
    backends = perception.perception_preset(args.perception)
    meta = topomap.MapMetadata()
    meta.camera, meta.perception = episode.teach_camera, backends
    tmap = topomap.build_map(teach, perception.Segmenter(backends, episode.teach_camera, scene),
                             perception.SegmentMatcher(backends, episode.teach_camera, scene),
                             topomap.MapBuildConfig(), meta)
    goal_image = tmap.image_count - 1
    goal = tango.NavGoal.image_mask(goal_image, teach[goal_image].instances == episode.goal_instance_id)

    # The Navigator sees the robot camera; gt back-ends need the scene's categories.
    config = tango.NavigatorConfig(controller="tango", goal_source="no-gt")
    config.camera, config.perception = episode.robot_camera, backends
    start = episode.start(sim.parse_difficulty(args.difficulty))
    navigator = tango.Navigator(config, tango.NavMap(tmap), goal, categories=scene, start_image=start.index)
    node, image, _ = navigator.resolved_goal
    print(f"map: {tmap.image_count} images, {tmap.graph.node_count} nodes, goal node {node} (image {image})")

    agent = sim.Agent(navmesh, episode.teach_poses[start.index])
    positions = [agent.pose.position]
    for step in range(args.max_steps):
        if sim.reached_goal(navmesh, agent.pose.position, episode):
            break
        obs = renderer.render(agent.pose, episode.robot_camera)
        out = navigator.step(obs.rgb, depth=obs.depth, instances=obs.instances)
        agent.apply(out.displacement)  # a simulator applies the per-step displacement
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
