# The AWS RoboMaker small house's outer walls (public/small_house.yaml) with people as a real
# body mesh instead of the built-in figure: public/people/smpl_male.obj (SMPL, CC BY 4.0; source,
# licence and what was changed in public/NOTICE). People placed with
#   ooe place (this file without objects) --people 4 --seed 1 \
#     --mesh people/smpl_male.obj --mesh-up-axis y
name: small_house_people
classes: [person]
world:
  type: sdf
  file: small_house/small_house_shell.world
  model_path: [small_house/models]
objects:
  - {id: person_1, class: person, mesh: people/smpl_male.obj, import: {up_axis: y},
     position_m: [5.625, 5.875, 0.0], yaw_deg: 2.2}
  - {id: person_2, class: person, mesh: people/smpl_male.obj, import: {up_axis: y},
     position_m: [7.625, 3.875, 0.0], yaw_deg: 332.8}
  - {id: person_3, class: person, mesh: people/smpl_male.obj, import: {up_axis: y},
     position_m: [-8.125, -3.875, 0.0], yaw_deg: 156.5}
  - {id: person_4, class: person, mesh: people/smpl_male.obj, import: {up_axis: y},
     position_m: [-7.875, 5.375, 0.0], yaw_deg: 283.1}
bounds_min_m: [-11.0, -7.0, 0.0]
bounds_max_m: [11.0, 7.0, 2.5]
start_m: [0.0, 0.0, 1.2]
mission_s: 900.0
