# Every built-in planner on the public worlds of scenarios/public/ (sources and licences in
# public/NOTICE), 10 seeds, 15 minutes: collisions, found counts and coverage in docs/results.md.
#   build/ooe sweep scenarios/public_sweep.yaml --out results/public --jobs 2
scenarios: [public/small_house.yaml, public/small_house_people.yaml, public/small_warehouse.yaml]
planners: [ours, ours_tracked, volumetric, aeos, frontier]
seeds: {from: 1, count: 10}
mission_minutes: 15
