<!--
  The staged bench dragon, Menagerie-style: the dragon model and the stage
  (floor, lights, the top and chase cameras, the <statistic> and <visual>
  settings). Open it in MuJoCo's viewer:

    python -m mujoco.viewer --mjcf render/scene.xml

  (the benches lie straight along -x, as the model lays them out; the
  moving, coloured dragon is python -m dragon_mj.view). dragon_mj.render
  compiles the same pair for any dragon model given with model-path.
-->
<mujoco model="bench_dragon_scene">
  <include file="../models/bench_dragon.xml" />
  <include file="stage.xml" />
</mujoco>
