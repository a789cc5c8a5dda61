# Every built-in planner on the public worlds of scenarios/public/ (sources and licences in
# public/NOTICE), 10 seeds, 15 minutes: collisions, found counts and coverage in docs/results.md.
#   build/ooe sweep experiments/public_sweep.yaml --out results/public --jobs 2
scenarios: [../scenarios/public/small_house.yaml, ../scenarios/public/small_house_people.yaml, ../scenarios/public/small_warehouse.yaml]
planners: [ours, ours_tracked, volumetric, aeos, frontier]
seeds: {from: 1, count: 10}
mission_minutes: 15
