<!--
  The stage for off-screen renders of the bench dragon: floor, lights and the
  two named cameras. It names no dragon: dragon_mj.render compiles a small
  wrapper that includes the dragon model given (models/bench_dragon.xml by
  default) and then this file, so any dragon model renders on the same stage.

  Written to be included after the dragon:
  - no <option>: the dragon's timestep and gravity are the model's own;
  - no <compiler> and no angles (only xyaxes and dir), so the result does not
    depend on the dragon's compiler angle unit;
  - nothing here collides (contype and conaffinity 0), so MuJoCo's contacts
    are those of the dragon alone.
  The <statistic> and <visual> sections are the stage's (the dragon model
  carries none it needs): the viewer's initial view of a 20 m wide dragon, a
  1920x1080 off-screen buffer (dragon_mj.render raises it to the requested
  frame size), no shadow map and no multisampling (each costs about a factor
  of 8 on a CPU renderer), near and far clipping planes as fractions of the
  extent, 12-sided handles (the 446 handle sites, drawn as cylinders, dominate
  the triangle count; MuJoCo's default 28 slices halve the frame rate on a CPU
  renderer for no visible gain at these scales), and box faces drawn as one
  quad each (numquads="1"; MuJoCo's default 4 splits each face into 4x4 for
  lights that vary across it, which the stage's directional lights do not:
  the same frames but for a few edge pixels, and the renderer's CPU time a
  quarter less at 223 benches, half at 2,000). dragon_mj.render draws no
  sites but the handles (site group 2), and those not in the top view.
-->
<mujoco model="dragon_stage">
  <statistic extent="20" center="0 0 0" />
  <visual>
    <global offwidth="1920" offheight="1080" />
    <map znear="0.01" zfar="50" />
    <quality shadowsize="0" offsamples="0" numslices="12" numstacks="2" numquads="1" />
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0" />
    <rgba haze="0.12 0.13 0.15 1" />
  </visual>

  <asset>
    <!-- 1 m squares: texuniform with texrepeat 0.5 puts one 2x2-check texture on every 2 m. -->
    <texture name="floor_checker" type="2d" builtin="checker" width="64" height="64"
             rgb1="0.20 0.21 0.23" rgb2="0.25 0.26 0.28" />
    <material name="floor_material" texture="floor_checker" texuniform="true" texrepeat="0.5 0.5"
              specular="0" shininess="0" reflectance="0" />
  </asset>

  <worldbody>
    <!-- The third size is the spacing of the plane's render grid (m): a coarse
         grid draws few quads, and with directional lights it looks the same. -->
    <geom name="stage_floor" type="plane" size="150 150 10" material="floor_material"
          contype="0" conaffinity="0" group="0" />
    <light name="stage_sun" directional="true" castshadow="false" pos="0 0 60" dir="0.2 0.3 -1"
           diffuse="0.55 0.55 0.55" specular="0 0 0" />

    <!-- Straight down, image x along world +x, image up along world +y.
         dragon_mj.render moves it per clip (x, y and height) so that every
         handle of every frame of the clip is in view. -->
    <camera name="top" pos="0 0 40" xyaxes="1 0 0 0 1 0" fovy="45" />

    <!-- A mocap rig that dragon_mj.render puts on the head's front handle,
         turned to the head's heading, every frame. The camera sits behind
         and above the head, looking forward and down. -->
    <body name="chase_rig" mocap="true">
      <camera name="chase" pos="-9 0 7" xyaxes="0 -1 0 0.6 0 0.8" fovy="55" />
    </body>
  </worldbody>
</mujoco>
