# A planner written in Python (examples/python/nearest_frontier.py, "py_frontier") swept beside
# ours and the C++ frontier explorer on the paper maze. Python planners run in ooe's Python
# package: python3 -m ooe sweep experiments/python_frontier_sweep.yaml --out results/py_frontier
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours, frontier, py_frontier]
python: [../examples/python/nearest_frontier.py]
seeds: {from: 1, count: 10}
mission_minutes: 15
