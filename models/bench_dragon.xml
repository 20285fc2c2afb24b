<mujoco model="bench_dragon">
  <compiler angle="radian" />
  <option timestep="0.01" gravity="0 0 0" />
  <statistic extent="20" center="0 0 0" />
  <visual>
    <global offwidth="1920" offheight="1080" />
    <quality shadowsize="0" offsamples="0" />
  </visual>
  <default>
    <default class="head">
      <default class="head_board">
        <geom size="1.705 0.15 1" type="box" group="3" gap="0.05" rgba="0.2 0.6 0.9 0.3" />
      </default>
      <default class="head_look">
        <geom size="1.705 0.15 0.02" type="box" contype="0" conaffinity="0" group="1" rgba="0.8 0.15 0.1 1" />
      </default>
      <default class="head_front">
        <geom size="0.0275 0.35 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.25 0.18 0.12 1" pos="1.43 0 0.35" />
        <site size="0.0275 0 0" pos="1.43 0 0" />
      </default>
      <default class="head_rear">
        <geom size="0.0275 0.35 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.25 0.18 0.12 1" pos="-1.43 0 0.35" />
        <site size="0.0275 0 0" pos="-1.43 0 0" />
      </default>
    </default>
    <default class="body">
      <default class="body_board">
        <geom size="1.1 0.15 1" type="box" group="3" gap="0.05" rgba="0.2 0.6 0.9 0.3" />
      </default>
      <default class="body_look">
        <geom size="1.1 0.15 0.02" type="box" contype="0" conaffinity="0" group="1" rgba="0.9 0.65 0.2 1" />
      </default>
      <default class="body_front">
        <geom size="0.0275 0.35 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.25 0.18 0.12 1" pos="0.825 0 0.35" />
        <site size="0.0275 0 0" pos="0.825 0 0" />
      </default>
      <default class="body_rear">
        <geom size="0.0275 0.35 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.25 0.18 0.12 1" pos="-0.825 0 0.35" />
        <site size="0.0275 0 0" pos="-0.825 0 0" />
      </default>
    </default>
    <default class="tail">
      <default class="tail_board">
        <geom size="1.1 0.15 1" type="box" group="3" gap="0.05" rgba="0.2 0.6 0.9 0.3" />
      </default>
      <default class="tail_look">
        <geom size="1.1 0.15 0.02" type="box" contype="0" conaffinity="0" group="1" rgba="0.55 0.3 0.15 1" />
      </default>
      <default class="tail_front">
        <geom size="0.0275 0.35 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.25 0.18 0.12 1" pos="0.825 0 0.35" />
        <site size="0.0275 0 0" pos="0.825 0 0" />
      </default>
      <default class="tail_rear">
        <geom size="0.0275 0.35 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.25 0.18 0.12 1" pos="-0.825 0 0.35" />
        <site size="0.0275 0 0" pos="-0.825 0 0" />
      </default>
    </default>
  </default>
  <worldbody>
    <body name="head" childclass="head" pos="-1.43 0 0">
      <joint name="head_free" class="main" type="free" />
      <geom name="head_board" class="head_board" />
      <geom name="head_look" class="head_look" pos="0 0 0.5" />
      <geom name="head_front_handle" class="head_front" />
      <geom name="head_rear_handle" class="head_rear" />
      <site name="head_front" class="head_front" />
      <site name="head_rear" class="head_rear" />
    </body>
    <body name="body_001" childclass="body" pos="-3.685 0 0">
      <joint name="body_001_free" class="main" type="free" />
      <geom name="body_001_board" class="body_board" />
      <geom name="body_001_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_001_front_handle" class="body_front" />
      <geom name="body_001_rear_handle" class="body_rear" />
      <site name="body_001_front" class="body_front" />
      <site name="body_001_rear" class="body_rear" />
    </body>
    <body name="body_002" childclass="body" pos="-5.335 0 0">
      <joint name="body_002_free" class="main" type="free" />
      <geom name="body_002_board" class="body_board" />
      <geom name="body_002_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_002_front_handle" class="body_front" />
      <geom name="body_002_rear_handle" class="body_rear" />
      <site name="body_002_front" class="body_front" />
      <site name="body_002_rear" class="body_rear" />
    </body>
    <body name="body_003" childclass="body" pos="-6.985 0 0">
      <joint name="body_003_free" class="main" type="free" />
      <geom name="body_003_board" class="body_board" />
      <geom name="body_003_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_003_front_handle" class="body_front" />
      <geom name="body_003_rear_handle" class="body_rear" />
      <site name="body_003_front" class="body_front" />
      <site name="body_003_rear" class="body_rear" />
    </body>
    <body name="body_004" childclass="body" pos="-8.635 0 0">
      <joint name="body_004_free" class="main" type="free" />
      <geom name="body_004_board" class="body_board" />
      <geom name="body_004_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_004_front_handle" class="body_front" />
      <geom name="body_004_rear_handle" class="body_rear" />
      <site name="body_004_front" class="body_front" />
      <site name="body_004_rear" class="body_rear" />
    </body>
    <body name="body_005" childclass="body" pos="-10.285 0 0">
      <joint name="body_005_free" class="main" type="free" />
      <geom name="body_005_board" class="body_board" />
      <geom name="body_005_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_005_front_handle" class="body_front" />
      <geom name="body_005_rear_handle" class="body_rear" />
      <site name="body_005_front" class="body_front" />
      <site name="body_005_rear" class="body_rear" />
    </body>
    <body name="body_006" childclass="body" pos="-11.935 0 0">
      <joint name="body_006_free" class="main" type="free" />
      <geom name="body_006_board" class="body_board" />
      <geom name="body_006_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_006_front_handle" class="body_front" />
      <geom name="body_006_rear_handle" class="body_rear" />
      <site name="body_006_front" class="body_front" />
      <site name="body_006_rear" class="body_rear" />
    </body>
    <body name="body_007" childclass="body" pos="-13.585 0 0">
      <joint name="body_007_free" class="main" type="free" />
      <geom name="body_007_board" class="body_board" />
      <geom name="body_007_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_007_front_handle" class="body_front" />
      <geom name="body_007_rear_handle" class="body_rear" />
      <site name="body_007_front" class="body_front" />
      <site name="body_007_rear" class="body_rear" />
    </body>
    <body name="body_008" childclass="body" pos="-15.235 0 0">
      <joint name="body_008_free" class="main" type="free" />
      <geom name="body_008_board" class="body_board" />
      <geom name="body_008_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_008_front_handle" class="body_front" />
      <geom name="body_008_rear_handle" class="body_rear" />
      <site name="body_008_front" class="body_front" />
      <site name="body_008_rear" class="body_rear" />
    </body>
    <body name="body_009" childclass="body" pos="-16.885 0 0">
      <joint name="body_009_free" class="main" type="free" />
      <geom name="body_009_board" class="body_board" />
      <geom name="body_009_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_009_front_handle" class="body_front" />
      <geom name="body_009_rear_handle" class="body_rear" />
      <site name="body_009_front" class="body_front" />
      <site name="body_009_rear" class="body_rear" />
    </body>
    <body name="body_010" childclass="body" pos="-18.535 0 0">
      <joint name="body_010_free" class="main" type="free" />
      <geom name="body_010_board" class="body_board" />
      <geom name="body_010_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_010_front_handle" class="body_front" />
      <geom name="body_010_rear_handle" class="body_rear" />
      <site name="body_010_front" class="body_front" />
      <site name="body_010_rear" class="body_rear" />
    </body>
    <body name="body_011" childclass="body" pos="-20.185 0 0">
      <joint name="body_011_free" class="main" type="free" />
      <geom name="body_011_board" class="body_board" />
      <geom name="body_011_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_011_front_handle" class="body_front" />
      <geom name="body_011_rear_handle" class="body_rear" />
      <site name="body_011_front" class="body_front" />
      <site name="body_011_rear" class="body_rear" />
    </body>
    <body name="body_012" childclass="body" pos="-21.835 0 0">
      <joint name="body_012_free" class="main" type="free" />
      <geom name="body_012_board" class="body_board" />
      <geom name="body_012_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_012_front_handle" class="body_front" />
      <geom name="body_012_rear_handle" class="body_rear" />
      <site name="body_012_front" class="body_front" />
      <site name="body_012_rear" class="body_rear" />
    </body>
    <body name="body_013" childclass="body" pos="-23.485 0 0">
      <joint name="body_013_free" class="main" type="free" />
      <geom name="body_013_board" class="body_board" />
      <geom name="body_013_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_013_front_handle" class="body_front" />
      <geom name="body_013_rear_handle" class="body_rear" />
      <site name="body_013_front" class="body_front" />
      <site name="body_013_rear" class="body_rear" />
    </body>
    <body name="body_014" childclass="body" pos="-25.135 0 0">
      <joint name="body_014_free" class="main" type="free" />
      <geom name="body_014_board" class="body_board" />
      <geom name="body_014_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_014_front_handle" class="body_front" />
      <geom name="body_014_rear_handle" class="body_rear" />
      <site name="body_014_front" class="body_front" />
      <site name="body_014_rear" class="body_rear" />
    </body>
    <body name="body_015" childclass="body" pos="-26.785 0 0">
      <joint name="body_015_free" class="main" type="free" />
      <geom name="body_015_board" class="body_board" />
      <geom name="body_015_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_015_front_handle" class="body_front" />
      <geom name="body_015_rear_handle" class="body_rear" />
      <site name="body_015_front" class="body_front" />
      <site name="body_015_rear" class="body_rear" />
    </body>
    <body name="body_016" childclass="body" pos="-28.435 0 0">
      <joint name="body_016_free" class="main" type="free" />
      <geom name="body_016_board" class="body_board" />
      <geom name="body_016_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_016_front_handle" class="body_front" />
      <geom name="body_016_rear_handle" class="body_rear" />
      <site name="body_016_front" class="body_front" />
      <site name="body_016_rear" class="body_rear" />
    </body>
    <body name="body_017" childclass="body" pos="-30.085 0 0">
      <joint name="body_017_free" class="main" type="free" />
      <geom name="body_017_board" class="body_board" />
      <geom name="body_017_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_017_front_handle" class="body_front" />
      <geom name="body_017_rear_handle" class="body_rear" />
      <site name="body_017_front" class="body_front" />
      <site name="body_017_rear" class="body_rear" />
    </body>
    <body name="body_018" childclass="body" pos="-31.735 0 0">
      <joint name="body_018_free" class="main" type="free" />
      <geom name="body_018_board" class="body_board" />
      <geom name="body_018_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_018_front_handle" class="body_front" />
      <geom name="body_018_rear_handle" class="body_rear" />
      <site name="body_018_front" class="body_front" />
      <site name="body_018_rear" class="body_rear" />
    </body>
    <body name="body_019" childclass="body" pos="-33.385 0 0">
      <joint name="body_019_free" class="main" type="free" />
      <geom name="body_019_board" class="body_board" />
      <geom name="body_019_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_019_front_handle" class="body_front" />
      <geom name="body_019_rear_handle" class="body_rear" />
      <site name="body_019_front" class="body_front" />
      <site name="body_019_rear" class="body_rear" />
    </body>
    <body name="body_020" childclass="body" pos="-35.035 0 0">
      <joint name="body_020_free" class="main" type="free" />
      <geom name="body_020_board" class="body_board" />
      <geom name="body_020_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_020_front_handle" class="body_front" />
      <geom name="body_020_rear_handle" class="body_rear" />
      <site name="body_020_front" class="body_front" />
      <site name="body_020_rear" class="body_rear" />
    </body>
    <body name="body_021" childclass="body" pos="-36.685 0 0">
      <joint name="body_021_free" class="main" type="free" />
      <geom name="body_021_board" class="body_board" />
      <geom name="body_021_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_021_front_handle" class="body_front" />
      <geom name="body_021_rear_handle" class="body_rear" />
      <site name="body_021_front" class="body_front" />
      <site name="body_021_rear" class="body_rear" />
    </body>
    <body name="body_022" childclass="body" pos="-38.335 0 0">
      <joint name="body_022_free" class="main" type="free" />
      <geom name="body_022_board" class="body_board" />
      <geom name="body_022_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_022_front_handle" class="body_front" />
      <geom name="body_022_rear_handle" class="body_rear" />
      <site name="body_022_front" class="body_front" />
      <site name="body_022_rear" class="body_rear" />
    </body>
    <body name="body_023" childclass="body" pos="-39.985 0 0">
      <joint name="body_023_free" class="main" type="free" />
      <geom name="body_023_board" class="body_board" />
      <geom name="body_023_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_023_front_handle" class="body_front" />
      <geom name="body_023_rear_handle" class="body_rear" />
      <site name="body_023_front" class="body_front" />
      <site name="body_023_rear" class="body_rear" />
    </body>
    <body name="body_024" childclass="body" pos="-41.635 0 0">
      <joint name="body_024_free" class="main" type="free" />
      <geom name="body_024_board" class="body_board" />
      <geom name="body_024_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_024_front_handle" class="body_front" />
      <geom name="body_024_rear_handle" class="body_rear" />
      <site name="body_024_front" class="body_front" />
      <site name="body_024_rear" class="body_rear" />
    </body>
    <body name="body_025" childclass="body" pos="-43.285 0 0">
      <joint name="body_025_free" class="main" type="free" />
      <geom name="body_025_board" class="body_board" />
      <geom name="body_025_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_025_front_handle" class="body_front" />
      <geom name="body_025_rear_handle" class="body_rear" />
      <site name="body_025_front" class="body_front" />
      <site name="body_025_rear" class="body_rear" />
    </body>
    <body name="body_026" childclass="body" pos="-44.935 0 0">
      <joint name="body_026_free" class="main" type="free" />
      <geom name="body_026_board" class="body_board" />
      <geom name="body_026_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_026_front_handle" class="body_front" />
      <geom name="body_026_rear_handle" class="body_rear" />
      <site name="body_026_front" class="body_front" />
      <site name="body_026_rear" class="body_rear" />
    </body>
    <body name="body_027" childclass="body" pos="-46.585 0 0">
      <joint name="body_027_free" class="main" type="free" />
      <geom name="body_027_board" class="body_board" />
      <geom name="body_027_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_027_front_handle" class="body_front" />
      <geom name="body_027_rear_handle" class="body_rear" />
      <site name="body_027_front" class="body_front" />
      <site name="body_027_rear" class="body_rear" />
    </body>
    <body name="body_028" childclass="body" pos="-48.235 0 0">
      <joint name="body_028_free" class="main" type="free" />
      <geom name="body_028_board" class="body_board" />
      <geom name="body_028_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_028_front_handle" class="body_front" />
      <geom name="body_028_rear_handle" class="body_rear" />
      <site name="body_028_front" class="body_front" />
      <site name="body_028_rear" class="body_rear" />
    </body>
    <body name="body_029" childclass="body" pos="-49.885 0 0">
      <joint name="body_029_free" class="main" type="free" />
      <geom name="body_029_board" class="body_board" />
      <geom name="body_029_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_029_front_handle" class="body_front" />
      <geom name="body_029_rear_handle" class="body_rear" />
      <site name="body_029_front" class="body_front" />
      <site name="body_029_rear" class="body_rear" />
    </body>
    <body name="body_030" childclass="body" pos="-51.535 0 0">
      <joint name="body_030_free" class="main" type="free" />
      <geom name="body_030_board" class="body_board" />
      <geom name="body_030_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_030_front_handle" class="body_front" />
      <geom name="body_030_rear_handle" class="body_rear" />
      <site name="body_030_front" class="body_front" />
      <site name="body_030_rear" class="body_rear" />
    </body>
    <body name="body_031" childclass="body" pos="-53.185 0 0">
      <joint name="body_031_free" class="main" type="free" />
      <geom name="body_031_board" class="body_board" />
      <geom name="body_031_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_031_front_handle" class="body_front" />
      <geom name="body_031_rear_handle" class="body_rear" />
      <site name="body_031_front" class="body_front" />
      <site name="body_031_rear" class="body_rear" />
    </body>
    <body name="body_032" childclass="body" pos="-54.835 0 0">
      <joint name="body_032_free" class="main" type="free" />
      <geom name="body_032_board" class="body_board" />
      <geom name="body_032_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_032_front_handle" class="body_front" />
      <geom name="body_032_rear_handle" class="body_rear" />
      <site name="body_032_front" class="body_front" />
      <site name="body_032_rear" class="body_rear" />
    </body>
    <body name="body_033" childclass="body" pos="-56.485 0 0">
      <joint name="body_033_free" class="main" type="free" />
      <geom name="body_033_board" class="body_board" />
      <geom name="body_033_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_033_front_handle" class="body_front" />
      <geom name="body_033_rear_handle" class="body_rear" />
      <site name="body_033_front" class="body_front" />
      <site name="body_033_rear" class="body_rear" />
    </body>
    <body name="body_034" childclass="body" pos="-58.135 0 0">
      <joint name="body_034_free" class="main" type="free" />
      <geom name="body_034_board" class="body_board" />
      <geom name="body_034_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_034_front_handle" class="body_front" />
      <geom name="body_034_rear_handle" class="body_rear" />
      <site name="body_034_front" class="body_front" />
      <site name="body_034_rear" class="body_rear" />
    </body>
    <body name="body_035" childclass="body" pos="-59.785 0 0">
      <joint name="body_035_free" class="main" type="free" />
      <geom name="body_035_board" class="body_board" />
      <geom name="body_035_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_035_front_handle" class="body_front" />
      <geom name="body_035_rear_handle" class="body_rear" />
      <site name="body_035_front" class="body_front" />
      <site name="body_035_rear" class="body_rear" />
    </body>
    <body name="body_036" childclass="body" pos="-61.435 0 0">
      <joint name="body_036_free" class="main" type="free" />
      <geom name="body_036_board" class="body_board" />
      <geom name="body_036_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_036_front_handle" class="body_front" />
      <geom name="body_036_rear_handle" class="body_rear" />
      <site name="body_036_front" class="body_front" />
      <site name="body_036_rear" class="body_rear" />
    </body>
    <body name="body_037" childclass="body" pos="-63.085 0 0">
      <joint name="body_037_free" class="main" type="free" />
      <geom name="body_037_board" class="body_board" />
      <geom name="body_037_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_037_front_handle" class="body_front" />
      <geom name="body_037_rear_handle" class="body_rear" />
      <site name="body_037_front" class="body_front" />
      <site name="body_037_rear" class="body_rear" />
    </body>
    <body name="body_038" childclass="body" pos="-64.735 0 0">
      <joint name="body_038_free" class="main" type="free" />
      <geom name="body_038_board" class="body_board" />
      <geom name="body_038_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_038_front_handle" class="body_front" />
      <geom name="body_038_rear_handle" class="body_rear" />
      <site name="body_038_front" class="body_front" />
      <site name="body_038_rear" class="body_rear" />
    </body>
    <body name="body_039" childclass="body" pos="-66.385 0 0">
      <joint name="body_039_free" class="main" type="free" />
      <geom name="body_039_board" class="body_board" />
      <geom name="body_039_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_039_front_handle" class="body_front" />
      <geom name="body_039_rear_handle" class="body_rear" />
      <site name="body_039_front" class="body_front" />
      <site name="body_039_rear" class="body_rear" />
    </body>
    <body name="body_040" childclass="body" pos="-68.035 0 0">
      <joint name="body_040_free" class="main" type="free" />
      <geom name="body_040_board" class="body_board" />
      <geom name="body_040_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_040_front_handle" class="body_front" />
      <geom name="body_040_rear_handle" class="body_rear" />
      <site name="body_040_front" class="body_front" />
      <site name="body_040_rear" class="body_rear" />
    </body>
    <body name="body_041" childclass="body" pos="-69.685 0 0">
      <joint name="body_041_free" class="main" type="free" />
      <geom name="body_041_board" class="body_board" />
      <geom name="body_041_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_041_front_handle" class="body_front" />
      <geom name="body_041_rear_handle" class="body_rear" />
      <site name="body_041_front" class="body_front" />
      <site name="body_041_rear" class="body_rear" />
    </body>
    <body name="body_042" childclass="body" pos="-71.335 0 0">
      <joint name="body_042_free" class="main" type="free" />
      <geom name="body_042_board" class="body_board" />
      <geom name="body_042_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_042_front_handle" class="body_front" />
      <geom name="body_042_rear_handle" class="body_rear" />
      <site name="body_042_front" class="body_front" />
      <site name="body_042_rear" class="body_rear" />
    </body>
    <body name="body_043" childclass="body" pos="-72.985 0 0">
      <joint name="body_043_free" class="main" type="free" />
      <geom name="body_043_board" class="body_board" />
      <geom name="body_043_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_043_front_handle" class="body_front" />
      <geom name="body_043_rear_handle" class="body_rear" />
      <site name="body_043_front" class="body_front" />
      <site name="body_043_rear" class="body_rear" />
    </body>
    <body name="body_044" childclass="body" pos="-74.635 0 0">
      <joint name="body_044_free" class="main" type="free" />
      <geom name="body_044_board" class="body_board" />
      <geom name="body_044_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_044_front_handle" class="body_front" />
      <geom name="body_044_rear_handle" class="body_rear" />
      <site name="body_044_front" class="body_front" />
      <site name="body_044_rear" class="body_rear" />
    </body>
    <body name="body_045" childclass="body" pos="-76.285 0 0">
      <joint name="body_045_free" class="main" type="free" />
      <geom name="body_045_board" class="body_board" />
      <geom name="body_045_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_045_front_handle" class="body_front" />
      <geom name="body_045_rear_handle" class="body_rear" />
      <site name="body_045_front" class="body_front" />
      <site name="body_045_rear" class="body_rear" />
    </body>
    <body name="body_046" childclass="body" pos="-77.935 0 0">
      <joint name="body_046_free" class="main" type="free" />
      <geom name="body_046_board" class="body_board" />
      <geom name="body_046_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_046_front_handle" class="body_front" />
      <geom name="body_046_rear_handle" class="body_rear" />
      <site name="body_046_front" class="body_front" />
      <site name="body_046_rear" class="body_rear" />
    </body>
    <body name="body_047" childclass="body" pos="-79.585 0 0">
      <joint name="body_047_free" class="main" type="free" />
      <geom name="body_047_board" class="body_board" />
      <geom name="body_047_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_047_front_handle" class="body_front" />
      <geom name="body_047_rear_handle" class="body_rear" />
      <site name="body_047_front" class="body_front" />
      <site name="body_047_rear" class="body_rear" />
    </body>
    <body name="body_048" childclass="body" pos="-81.235 0 0">
      <joint name="body_048_free" class="main" type="free" />
      <geom name="body_048_board" class="body_board" />
      <geom name="body_048_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_048_front_handle" class="body_front" />
      <geom name="body_048_rear_handle" class="body_rear" />
      <site name="body_048_front" class="body_front" />
      <site name="body_048_rear" class="body_rear" />
    </body>
    <body name="body_049" childclass="body" pos="-82.885 0 0">
      <joint name="body_049_free" class="main" type="free" />
      <geom name="body_049_board" class="body_board" />
      <geom name="body_049_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_049_front_handle" class="body_front" />
      <geom name="body_049_rear_handle" class="body_rear" />
      <site name="body_049_front" class="body_front" />
      <site name="body_049_rear" class="body_rear" />
    </body>
    <body name="body_050" childclass="body" pos="-84.535 0 0">
      <joint name="body_050_free" class="main" type="free" />
      <geom name="body_050_board" class="body_board" />
      <geom name="body_050_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_050_front_handle" class="body_front" />
      <geom name="body_050_rear_handle" class="body_rear" />
      <site name="body_050_front" class="body_front" />
      <site name="body_050_rear" class="body_rear" />
    </body>
    <body name="body_051" childclass="body" pos="-86.185 0 0">
      <joint name="body_051_free" class="main" type="free" />
      <geom name="body_051_board" class="body_board" />
      <geom name="body_051_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_051_front_handle" class="body_front" />
      <geom name="body_051_rear_handle" class="body_rear" />
      <site name="body_051_front" class="body_front" />
      <site name="body_051_rear" class="body_rear" />
    </body>
    <body name="body_052" childclass="body" pos="-87.835 0 0">
      <joint name="body_052_free" class="main" type="free" />
      <geom name="body_052_board" class="body_board" />
      <geom name="body_052_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_052_front_handle" class="body_front" />
      <geom name="body_052_rear_handle" class="body_rear" />
      <site name="body_052_front" class="body_front" />
      <site name="body_052_rear" class="body_rear" />
    </body>
    <body name="body_053" childclass="body" pos="-89.485 0 0">
      <joint name="body_053_free" class="main" type="free" />
      <geom name="body_053_board" class="body_board" />
      <geom name="body_053_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_053_front_handle" class="body_front" />
      <geom name="body_053_rear_handle" class="body_rear" />
      <site name="body_053_front" class="body_front" />
      <site name="body_053_rear" class="body_rear" />
    </body>
    <body name="body_054" childclass="body" pos="-91.135 0 0">
      <joint name="body_054_free" class="main" type="free" />
      <geom name="body_054_board" class="body_board" />
      <geom name="body_054_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_054_front_handle" class="body_front" />
      <geom name="body_054_rear_handle" class="body_rear" />
      <site name="body_054_front" class="body_front" />
      <site name="body_054_rear" class="body_rear" />
    </body>
    <body name="body_055" childclass="body" pos="-92.785 0 0">
      <joint name="body_055_free" class="main" type="free" />
      <geom name="body_055_board" class="body_board" />
      <geom name="body_055_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_055_front_handle" class="body_front" />
      <geom name="body_055_rear_handle" class="body_rear" />
      <site name="body_055_front" class="body_front" />
      <site name="body_055_rear" class="body_rear" />
    </body>
    <body name="body_056" childclass="body" pos="-94.435 0 0">
      <joint name="body_056_free" class="main" type="free" />
      <geom name="body_056_board" class="body_board" />
      <geom name="body_056_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_056_front_handle" class="body_front" />
      <geom name="body_056_rear_handle" class="body_rear" />
      <site name="body_056_front" class="body_front" />
      <site name="body_056_rear" class="body_rear" />
    </body>
    <body name="body_057" childclass="body" pos="-96.085 0 0">
      <joint name="body_057_free" class="main" type="free" />
      <geom name="body_057_board" class="body_board" />
      <geom name="body_057_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_057_front_handle" class="body_front" />
      <geom name="body_057_rear_handle" class="body_rear" />
      <site name="body_057_front" class="body_front" />
      <site name="body_057_rear" class="body_rear" />
    </body>
    <body name="body_058" childclass="body" pos="-97.735 0 0">
      <joint name="body_058_free" class="main" type="free" />
      <geom name="body_058_board" class="body_board" />
      <geom name="body_058_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_058_front_handle" class="body_front" />
      <geom name="body_058_rear_handle" class="body_rear" />
      <site name="body_058_front" class="body_front" />
      <site name="body_058_rear" class="body_rear" />
    </body>
    <body name="body_059" childclass="body" pos="-99.385 0 0">
      <joint name="body_059_free" class="main" type="free" />
      <geom name="body_059_board" class="body_board" />
      <geom name="body_059_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_059_front_handle" class="body_front" />
      <geom name="body_059_rear_handle" class="body_rear" />
      <site name="body_059_front" class="body_front" />
      <site name="body_059_rear" class="body_rear" />
    </body>
    <body name="body_060" childclass="body" pos="-101.035 0 0">
      <joint name="body_060_free" class="main" type="free" />
      <geom name="body_060_board" class="body_board" />
      <geom name="body_060_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_060_front_handle" class="body_front" />
      <geom name="body_060_rear_handle" class="body_rear" />
      <site name="body_060_front" class="body_front" />
      <site name="body_060_rear" class="body_rear" />
    </body>
    <body name="body_061" childclass="body" pos="-102.685 0 0">
      <joint name="body_061_free" class="main" type="free" />
      <geom name="body_061_board" class="body_board" />
      <geom name="body_061_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_061_front_handle" class="body_front" />
      <geom name="body_061_rear_handle" class="body_rear" />
      <site name="body_061_front" class="body_front" />
      <site name="body_061_rear" class="body_rear" />
    </body>
    <body name="body_062" childclass="body" pos="-104.335 0 0">
      <joint name="body_062_free" class="main" type="free" />
      <geom name="body_062_board" class="body_board" />
      <geom name="body_062_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_062_front_handle" class="body_front" />
      <geom name="body_062_rear_handle" class="body_rear" />
      <site name="body_062_front" class="body_front" />
      <site name="body_062_rear" class="body_rear" />
    </body>
    <body name="body_063" childclass="body" pos="-105.985 0 0">
      <joint name="body_063_free" class="main" type="free" />
      <geom name="body_063_board" class="body_board" />
      <geom name="body_063_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_063_front_handle" class="body_front" />
      <geom name="body_063_rear_handle" class="body_rear" />
      <site name="body_063_front" class="body_front" />
      <site name="body_063_rear" class="body_rear" />
    </body>
    <body name="body_064" childclass="body" pos="-107.635 0 0">
      <joint name="body_064_free" class="main" type="free" />
      <geom name="body_064_board" class="body_board" />
      <geom name="body_064_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_064_front_handle" class="body_front" />
      <geom name="body_064_rear_handle" class="body_rear" />
      <site name="body_064_front" class="body_front" />
      <site name="body_064_rear" class="body_rear" />
    </body>
    <body name="body_065" childclass="body" pos="-109.285 0 0">
      <joint name="body_065_free" class="main" type="free" />
      <geom name="body_065_board" class="body_board" />
      <geom name="body_065_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_065_front_handle" class="body_front" />
      <geom name="body_065_rear_handle" class="body_rear" />
      <site name="body_065_front" class="body_front" />
      <site name="body_065_rear" class="body_rear" />
    </body>
    <body name="body_066" childclass="body" pos="-110.935 0 0">
      <joint name="body_066_free" class="main" type="free" />
      <geom name="body_066_board" class="body_board" />
      <geom name="body_066_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_066_front_handle" class="body_front" />
      <geom name="body_066_rear_handle" class="body_rear" />
      <site name="body_066_front" class="body_front" />
      <site name="body_066_rear" class="body_rear" />
    </body>
    <body name="body_067" childclass="body" pos="-112.585 0 0">
      <joint name="body_067_free" class="main" type="free" />
      <geom name="body_067_board" class="body_board" />
      <geom name="body_067_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_067_front_handle" class="body_front" />
      <geom name="body_067_rear_handle" class="body_rear" />
      <site name="body_067_front" class="body_front" />
      <site name="body_067_rear" class="body_rear" />
    </body>
    <body name="body_068" childclass="body" pos="-114.235 0 0">
      <joint name="body_068_free" class="main" type="free" />
      <geom name="body_068_board" class="body_board" />
      <geom name="body_068_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_068_front_handle" class="body_front" />
      <geom name="body_068_rear_handle" class="body_rear" />
      <site name="body_068_front" class="body_front" />
      <site name="body_068_rear" class="body_rear" />
    </body>
    <body name="body_069" childclass="body" pos="-115.885 0 0">
      <joint name="body_069_free" class="main" type="free" />
      <geom name="body_069_board" class="body_board" />
      <geom name="body_069_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_069_front_handle" class="body_front" />
      <geom name="body_069_rear_handle" class="body_rear" />
      <site name="body_069_front" class="body_front" />
      <site name="body_069_rear" class="body_rear" />
    </body>
    <body name="body_070" childclass="body" pos="-117.535 0 0">
      <joint name="body_070_free" class="main" type="free" />
      <geom name="body_070_board" class="body_board" />
      <geom name="body_070_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_070_front_handle" class="body_front" />
      <geom name="body_070_rear_handle" class="body_rear" />
      <site name="body_070_front" class="body_front" />
      <site name="body_070_rear" class="body_rear" />
    </body>
    <body name="body_071" childclass="body" pos="-119.185 0 0">
      <joint name="body_071_free" class="main" type="free" />
      <geom name="body_071_board" class="body_board" />
      <geom name="body_071_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_071_front_handle" class="body_front" />
      <geom name="body_071_rear_handle" class="body_rear" />
      <site name="body_071_front" class="body_front" />
      <site name="body_071_rear" class="body_rear" />
    </body>
    <body name="body_072" childclass="body" pos="-120.835 0 0">
      <joint name="body_072_free" class="main" type="free" />
      <geom name="body_072_board" class="body_board" />
      <geom name="body_072_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_072_front_handle" class="body_front" />
      <geom name="body_072_rear_handle" class="body_rear" />
      <site name="body_072_front" class="body_front" />
      <site name="body_072_rear" class="body_rear" />
    </body>
    <body name="body_073" childclass="body" pos="-122.485 0 0">
      <joint name="body_073_free" class="main" type="free" />
      <geom name="body_073_board" class="body_board" />
      <geom name="body_073_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_073_front_handle" class="body_front" />
      <geom name="body_073_rear_handle" class="body_rear" />
      <site name="body_073_front" class="body_front" />
      <site name="body_073_rear" class="body_rear" />
    </body>
    <body name="body_074" childclass="body" pos="-124.135 0 0">
      <joint name="body_074_free" class="main" type="free" />
      <geom name="body_074_board" class="body_board" />
      <geom name="body_074_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_074_front_handle" class="body_front" />
      <geom name="body_074_rear_handle" class="body_rear" />
      <site name="body_074_front" class="body_front" />
      <site name="body_074_rear" class="body_rear" />
    </body>
    <body name="body_075" childclass="body" pos="-125.785 0 0">
      <joint name="body_075_free" class="main" type="free" />
      <geom name="body_075_board" class="body_board" />
      <geom name="body_075_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_075_front_handle" class="body_front" />
      <geom name="body_075_rear_handle" class="body_rear" />
      <site name="body_075_front" class="body_front" />
      <site name="body_075_rear" class="body_rear" />
    </body>
    <body name="body_076" childclass="body" pos="-127.435 0 0">
      <joint name="body_076_free" class="main" type="free" />
      <geom name="body_076_board" class="body_board" />
      <geom name="body_076_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_076_front_handle" class="body_front" />
      <geom name="body_076_rear_handle" class="body_rear" />
      <site name="body_076_front" class="body_front" />
      <site name="body_076_rear" class="body_rear" />
    </body>
    <body name="body_077" childclass="body" pos="-129.085 0 0">
      <joint name="body_077_free" class="main" type="free" />
      <geom name="body_077_board" class="body_board" />
      <geom name="body_077_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_077_front_handle" class="body_front" />
      <geom name="body_077_rear_handle" class="body_rear" />
      <site name="body_077_front" class="body_front" />
      <site name="body_077_rear" class="body_rear" />
    </body>
    <body name="body_078" childclass="body" pos="-130.735 0 0">
      <joint name="body_078_free" class="main" type="free" />
      <geom name="body_078_board" class="body_board" />
      <geom name="body_078_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_078_front_handle" class="body_front" />
      <geom name="body_078_rear_handle" class="body_rear" />
      <site name="body_078_front" class="body_front" />
      <site name="body_078_rear" class="body_rear" />
    </body>
    <body name="body_079" childclass="body" pos="-132.385 0 0">
      <joint name="body_079_free" class="main" type="free" />
      <geom name="body_079_board" class="body_board" />
      <geom name="body_079_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_079_front_handle" class="body_front" />
      <geom name="body_079_rear_handle" class="body_rear" />
      <site name="body_079_front" class="body_front" />
      <site name="body_079_rear" class="body_rear" />
    </body>
    <body name="body_080" childclass="body" pos="-134.035 0 0">
      <joint name="body_080_free" class="main" type="free" />
      <geom name="body_080_board" class="body_board" />
      <geom name="body_080_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_080_front_handle" class="body_front" />
      <geom name="body_080_rear_handle" class="body_rear" />
      <site name="body_080_front" class="body_front" />
      <site name="body_080_rear" class="body_rear" />
    </body>
    <body name="body_081" childclass="body" pos="-135.685 0 0">
      <joint name="body_081_free" class="main" type="free" />
      <geom name="body_081_board" class="body_board" />
      <geom name="body_081_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_081_front_handle" class="body_front" />
      <geom name="body_081_rear_handle" class="body_rear" />
      <site name="body_081_front" class="body_front" />
      <site name="body_081_rear" class="body_rear" />
    </body>
    <body name="body_082" childclass="body" pos="-137.335 0 0">
      <joint name="body_082_free" class="main" type="free" />
      <geom name="body_082_board" class="body_board" />
      <geom name="body_082_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_082_front_handle" class="body_front" />
      <geom name="body_082_rear_handle" class="body_rear" />
      <site name="body_082_front" class="body_front" />
      <site name="body_082_rear" class="body_rear" />
    </body>
    <body name="body_083" childclass="body" pos="-138.985 0 0">
      <joint name="body_083_free" class="main" type="free" />
      <geom name="body_083_board" class="body_board" />
      <geom name="body_083_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_083_front_handle" class="body_front" />
      <geom name="body_083_rear_handle" class="body_rear" />
      <site name="body_083_front" class="body_front" />
      <site name="body_083_rear" class="body_rear" />
    </body>
    <body name="body_084" childclass="body" pos="-140.635 0 0">
      <joint name="body_084_free" class="main" type="free" />
      <geom name="body_084_board" class="body_board" />
      <geom name="body_084_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_084_front_handle" class="body_front" />
      <geom name="body_084_rear_handle" class="body_rear" />
      <site name="body_084_front" class="body_front" />
      <site name="body_084_rear" class="body_rear" />
    </body>
    <body name="body_085" childclass="body" pos="-142.285 0 0">
      <joint name="body_085_free" class="main" type="free" />
      <geom name="body_085_board" class="body_board" />
      <geom name="body_085_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_085_front_handle" class="body_front" />
      <geom name="body_085_rear_handle" class="body_rear" />
      <site name="body_085_front" class="body_front" />
      <site name="body_085_rear" class="body_rear" />
    </body>
    <body name="body_086" childclass="body" pos="-143.935 0 0">
      <joint name="body_086_free" class="main" type="free" />
      <geom name="body_086_board" class="body_board" />
      <geom name="body_086_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_086_front_handle" class="body_front" />
      <geom name="body_086_rear_handle" class="body_rear" />
      <site name="body_086_front" class="body_front" />
      <site name="body_086_rear" class="body_rear" />
    </body>
    <body name="body_087" childclass="body" pos="-145.585 0 0">
      <joint name="body_087_free" class="main" type="free" />
      <geom name="body_087_board" class="body_board" />
      <geom name="body_087_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_087_front_handle" class="body_front" />
      <geom name="body_087_rear_handle" class="body_rear" />
      <site name="body_087_front" class="body_front" />
      <site name="body_087_rear" class="body_rear" />
    </body>
    <body name="body_088" childclass="body" pos="-147.235 0 0">
      <joint name="body_088_free" class="main" type="free" />
      <geom name="body_088_board" class="body_board" />
      <geom name="body_088_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_088_front_handle" class="body_front" />
      <geom name="body_088_rear_handle" class="body_rear" />
      <site name="body_088_front" class="body_front" />
      <site name="body_088_rear" class="body_rear" />
    </body>
    <body name="body_089" childclass="body" pos="-148.885 0 0">
      <joint name="body_089_free" class="main" type="free" />
      <geom name="body_089_board" class="body_board" />
      <geom name="body_089_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_089_front_handle" class="body_front" />
      <geom name="body_089_rear_handle" class="body_rear" />
      <site name="body_089_front" class="body_front" />
      <site name="body_089_rear" class="body_rear" />
    </body>
    <body name="body_090" childclass="body" pos="-150.535 0 0">
      <joint name="body_090_free" class="main" type="free" />
      <geom name="body_090_board" class="body_board" />
      <geom name="body_090_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_090_front_handle" class="body_front" />
      <geom name="body_090_rear_handle" class="body_rear" />
      <site name="body_090_front" class="body_front" />
      <site name="body_090_rear" class="body_rear" />
    </body>
    <body name="body_091" childclass="body" pos="-152.185 0 0">
      <joint name="body_091_free" class="main" type="free" />
      <geom name="body_091_board" class="body_board" />
      <geom name="body_091_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_091_front_handle" class="body_front" />
      <geom name="body_091_rear_handle" class="body_rear" />
      <site name="body_091_front" class="body_front" />
      <site name="body_091_rear" class="body_rear" />
    </body>
    <body name="body_092" childclass="body" pos="-153.835 0 0">
      <joint name="body_092_free" class="main" type="free" />
      <geom name="body_092_board" class="body_board" />
      <geom name="body_092_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_092_front_handle" class="body_front" />
      <geom name="body_092_rear_handle" class="body_rear" />
      <site name="body_092_front" class="body_front" />
      <site name="body_092_rear" class="body_rear" />
    </body>
    <body name="body_093" childclass="body" pos="-155.485 0 0">
      <joint name="body_093_free" class="main" type="free" />
      <geom name="body_093_board" class="body_board" />
      <geom name="body_093_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_093_front_handle" class="body_front" />
      <geom name="body_093_rear_handle" class="body_rear" />
      <site name="body_093_front" class="body_front" />
      <site name="body_093_rear" class="body_rear" />
    </body>
    <body name="body_094" childclass="body" pos="-157.135 0 0">
      <joint name="body_094_free" class="main" type="free" />
      <geom name="body_094_board" class="body_board" />
      <geom name="body_094_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_094_front_handle" class="body_front" />
      <geom name="body_094_rear_handle" class="body_rear" />
      <site name="body_094_front" class="body_front" />
      <site name="body_094_rear" class="body_rear" />
    </body>
    <body name="body_095" childclass="body" pos="-158.785 0 0">
      <joint name="body_095_free" class="main" type="free" />
      <geom name="body_095_board" class="body_board" />
      <geom name="body_095_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_095_front_handle" class="body_front" />
      <geom name="body_095_rear_handle" class="body_rear" />
      <site name="body_095_front" class="body_front" />
      <site name="body_095_rear" class="body_rear" />
    </body>
    <body name="body_096" childclass="body" pos="-160.435 0 0">
      <joint name="body_096_free" class="main" type="free" />
      <geom name="body_096_board" class="body_board" />
      <geom name="body_096_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_096_front_handle" class="body_front" />
      <geom name="body_096_rear_handle" class="body_rear" />
      <site name="body_096_front" class="body_front" />
      <site name="body_096_rear" class="body_rear" />
    </body>
    <body name="body_097" childclass="body" pos="-162.085 0 0">
      <joint name="body_097_free" class="main" type="free" />
      <geom name="body_097_board" class="body_board" />
      <geom name="body_097_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_097_front_handle" class="body_front" />
      <geom name="body_097_rear_handle" class="body_rear" />
      <site name="body_097_front" class="body_front" />
      <site name="body_097_rear" class="body_rear" />
    </body>
    <body name="body_098" childclass="body" pos="-163.735 0 0">
      <joint name="body_098_free" class="main" type="free" />
      <geom name="body_098_board" class="body_board" />
      <geom name="body_098_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_098_front_handle" class="body_front" />
      <geom name="body_098_rear_handle" class="body_rear" />
      <site name="body_098_front" class="body_front" />
      <site name="body_098_rear" class="body_rear" />
    </body>
    <body name="body_099" childclass="body" pos="-165.385 0 0">
      <joint name="body_099_free" class="main" type="free" />
      <geom name="body_099_board" class="body_board" />
      <geom name="body_099_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_099_front_handle" class="body_front" />
      <geom name="body_099_rear_handle" class="body_rear" />
      <site name="body_099_front" class="body_front" />
      <site name="body_099_rear" class="body_rear" />
    </body>
    <body name="body_100" childclass="body" pos="-167.035 0 0">
      <joint name="body_100_free" class="main" type="free" />
      <geom name="body_100_board" class="body_board" />
      <geom name="body_100_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_100_front_handle" class="body_front" />
      <geom name="body_100_rear_handle" class="body_rear" />
      <site name="body_100_front" class="body_front" />
      <site name="body_100_rear" class="body_rear" />
    </body>
    <body name="body_101" childclass="body" pos="-168.685 0 0">
      <joint name="body_101_free" class="main" type="free" />
      <geom name="body_101_board" class="body_board" />
      <geom name="body_101_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_101_front_handle" class="body_front" />
      <geom name="body_101_rear_handle" class="body_rear" />
      <site name="body_101_front" class="body_front" />
      <site name="body_101_rear" class="body_rear" />
    </body>
    <body name="body_102" childclass="body" pos="-170.335 0 0">
      <joint name="body_102_free" class="main" type="free" />
      <geom name="body_102_board" class="body_board" />
      <geom name="body_102_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_102_front_handle" class="body_front" />
      <geom name="body_102_rear_handle" class="body_rear" />
      <site name="body_102_front" class="body_front" />
      <site name="body_102_rear" class="body_rear" />
    </body>
    <body name="body_103" childclass="body" pos="-171.985 0 0">
      <joint name="body_103_free" class="main" type="free" />
      <geom name="body_103_board" class="body_board" />
      <geom name="body_103_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_103_front_handle" class="body_front" />
      <geom name="body_103_rear_handle" class="body_rear" />
      <site name="body_103_front" class="body_front" />
      <site name="body_103_rear" class="body_rear" />
    </body>
    <body name="body_104" childclass="body" pos="-173.635 0 0">
      <joint name="body_104_free" class="main" type="free" />
      <geom name="body_104_board" class="body_board" />
      <geom name="body_104_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_104_front_handle" class="body_front" />
      <geom name="body_104_rear_handle" class="body_rear" />
      <site name="body_104_front" class="body_front" />
      <site name="body_104_rear" class="body_rear" />
    </body>
    <body name="body_105" childclass="body" pos="-175.285 0 0">
      <joint name="body_105_free" class="main" type="free" />
      <geom name="body_105_board" class="body_board" />
      <geom name="body_105_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_105_front_handle" class="body_front" />
      <geom name="body_105_rear_handle" class="body_rear" />
      <site name="body_105_front" class="body_front" />
      <site name="body_105_rear" class="body_rear" />
    </body>
    <body name="body_106" childclass="body" pos="-176.935 0 0">
      <joint name="body_106_free" class="main" type="free" />
      <geom name="body_106_board" class="body_board" />
      <geom name="body_106_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_106_front_handle" class="body_front" />
      <geom name="body_106_rear_handle" class="body_rear" />
      <site name="body_106_front" class="body_front" />
      <site name="body_106_rear" class="body_rear" />
    </body>
    <body name="body_107" childclass="body" pos="-178.585 0 0">
      <joint name="body_107_free" class="main" type="free" />
      <geom name="body_107_board" class="body_board" />
      <geom name="body_107_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_107_front_handle" class="body_front" />
      <geom name="body_107_rear_handle" class="body_rear" />
      <site name="body_107_front" class="body_front" />
      <site name="body_107_rear" class="body_rear" />
    </body>
    <body name="body_108" childclass="body" pos="-180.235 0 0">
      <joint name="body_108_free" class="main" type="free" />
      <geom name="body_108_board" class="body_board" />
      <geom name="body_108_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_108_front_handle" class="body_front" />
      <geom name="body_108_rear_handle" class="body_rear" />
      <site name="body_108_front" class="body_front" />
      <site name="body_108_rear" class="body_rear" />
    </body>
    <body name="body_109" childclass="body" pos="-181.885 0 0">
      <joint name="body_109_free" class="main" type="free" />
      <geom name="body_109_board" class="body_board" />
      <geom name="body_109_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_109_front_handle" class="body_front" />
      <geom name="body_109_rear_handle" class="body_rear" />
      <site name="body_109_front" class="body_front" />
      <site name="body_109_rear" class="body_rear" />
    </body>
    <body name="body_110" childclass="body" pos="-183.535 0 0">
      <joint name="body_110_free" class="main" type="free" />
      <geom name="body_110_board" class="body_board" />
      <geom name="body_110_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_110_front_handle" class="body_front" />
      <geom name="body_110_rear_handle" class="body_rear" />
      <site name="body_110_front" class="body_front" />
      <site name="body_110_rear" class="body_rear" />
    </body>
    <body name="body_111" childclass="body" pos="-185.185 0 0">
      <joint name="body_111_free" class="main" type="free" />
      <geom name="body_111_board" class="body_board" />
      <geom name="body_111_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_111_front_handle" class="body_front" />
      <geom name="body_111_rear_handle" class="body_rear" />
      <site name="body_111_front" class="body_front" />
      <site name="body_111_rear" class="body_rear" />
    </body>
    <body name="body_112" childclass="body" pos="-186.835 0 0">
      <joint name="body_112_free" class="main" type="free" />
      <geom name="body_112_board" class="body_board" />
      <geom name="body_112_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_112_front_handle" class="body_front" />
      <geom name="body_112_rear_handle" class="body_rear" />
      <site name="body_112_front" class="body_front" />
      <site name="body_112_rear" class="body_rear" />
    </body>
    <body name="body_113" childclass="body" pos="-188.485 0 0">
      <joint name="body_113_free" class="main" type="free" />
      <geom name="body_113_board" class="body_board" />
      <geom name="body_113_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_113_front_handle" class="body_front" />
      <geom name="body_113_rear_handle" class="body_rear" />
      <site name="body_113_front" class="body_front" />
      <site name="body_113_rear" class="body_rear" />
    </body>
    <body name="body_114" childclass="body" pos="-190.135 0 0">
      <joint name="body_114_free" class="main" type="free" />
      <geom name="body_114_board" class="body_board" />
      <geom name="body_114_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_114_front_handle" class="body_front" />
      <geom name="body_114_rear_handle" class="body_rear" />
      <site name="body_114_front" class="body_front" />
      <site name="body_114_rear" class="body_rear" />
    </body>
    <body name="body_115" childclass="body" pos="-191.785 0 0">
      <joint name="body_115_free" class="main" type="free" />
      <geom name="body_115_board" class="body_board" />
      <geom name="body_115_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_115_front_handle" class="body_front" />
      <geom name="body_115_rear_handle" class="body_rear" />
      <site name="body_115_front" class="body_front" />
      <site name="body_115_rear" class="body_rear" />
    </body>
    <body name="body_116" childclass="body" pos="-193.435 0 0">
      <joint name="body_116_free" class="main" type="free" />
      <geom name="body_116_board" class="body_board" />
      <geom name="body_116_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_116_front_handle" class="body_front" />
      <geom name="body_116_rear_handle" class="body_rear" />
      <site name="body_116_front" class="body_front" />
      <site name="body_116_rear" class="body_rear" />
    </body>
    <body name="body_117" childclass="body" pos="-195.085 0 0">
      <joint name="body_117_free" class="main" type="free" />
      <geom name="body_117_board" class="body_board" />
      <geom name="body_117_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_117_front_handle" class="body_front" />
      <geom name="body_117_rear_handle" class="body_rear" />
      <site name="body_117_front" class="body_front" />
      <site name="body_117_rear" class="body_rear" />
    </body>
    <body name="body_118" childclass="body" pos="-196.735 0 0">
      <joint name="body_118_free" class="main" type="free" />
      <geom name="body_118_board" class="body_board" />
      <geom name="body_118_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_118_front_handle" class="body_front" />
      <geom name="body_118_rear_handle" class="body_rear" />
      <site name="body_118_front" class="body_front" />
      <site name="body_118_rear" class="body_rear" />
    </body>
    <body name="body_119" childclass="body" pos="-198.385 0 0">
      <joint name="body_119_free" class="main" type="free" />
      <geom name="body_119_board" class="body_board" />
      <geom name="body_119_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_119_front_handle" class="body_front" />
      <geom name="body_119_rear_handle" class="body_rear" />
      <site name="body_119_front" class="body_front" />
      <site name="body_119_rear" class="body_rear" />
    </body>
    <body name="body_120" childclass="body" pos="-200.035 0 0">
      <joint name="body_120_free" class="main" type="free" />
      <geom name="body_120_board" class="body_board" />
      <geom name="body_120_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_120_front_handle" class="body_front" />
      <geom name="body_120_rear_handle" class="body_rear" />
      <site name="body_120_front" class="body_front" />
      <site name="body_120_rear" class="body_rear" />
    </body>
    <body name="body_121" childclass="body" pos="-201.685 0 0">
      <joint name="body_121_free" class="main" type="free" />
      <geom name="body_121_board" class="body_board" />
      <geom name="body_121_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_121_front_handle" class="body_front" />
      <geom name="body_121_rear_handle" class="body_rear" />
      <site name="body_121_front" class="body_front" />
      <site name="body_121_rear" class="body_rear" />
    </body>
    <body name="body_122" childclass="body" pos="-203.335 0 0">
      <joint name="body_122_free" class="main" type="free" />
      <geom name="body_122_board" class="body_board" />
      <geom name="body_122_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_122_front_handle" class="body_front" />
      <geom name="body_122_rear_handle" class="body_rear" />
      <site name="body_122_front" class="body_front" />
      <site name="body_122_rear" class="body_rear" />
    </body>
    <body name="body_123" childclass="body" pos="-204.985 0 0">
      <joint name="body_123_free" class="main" type="free" />
      <geom name="body_123_board" class="body_board" />
      <geom name="body_123_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_123_front_handle" class="body_front" />
      <geom name="body_123_rear_handle" class="body_rear" />
      <site name="body_123_front" class="body_front" />
      <site name="body_123_rear" class="body_rear" />
    </body>
    <body name="body_124" childclass="body" pos="-206.635 0 0">
      <joint name="body_124_free" class="main" type="free" />
      <geom name="body_124_board" class="body_board" />
      <geom name="body_124_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_124_front_handle" class="body_front" />
      <geom name="body_124_rear_handle" class="body_rear" />
      <site name="body_124_front" class="body_front" />
      <site name="body_124_rear" class="body_rear" />
    </body>
    <body name="body_125" childclass="body" pos="-208.285 0 0">
      <joint name="body_125_free" class="main" type="free" />
      <geom name="body_125_board" class="body_board" />
      <geom name="body_125_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_125_front_handle" class="body_front" />
      <geom name="body_125_rear_handle" class="body_rear" />
      <site name="body_125_front" class="body_front" />
      <site name="body_125_rear" class="body_rear" />
    </body>
    <body name="body_126" childclass="body" pos="-209.935 0 0">
      <joint name="body_126_free" class="main" type="free" />
      <geom name="body_126_board" class="body_board" />
      <geom name="body_126_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_126_front_handle" class="body_front" />
      <geom name="body_126_rear_handle" class="body_rear" />
      <site name="body_126_front" class="body_front" />
      <site name="body_126_rear" class="body_rear" />
    </body>
    <body name="body_127" childclass="body" pos="-211.585 0 0">
      <joint name="body_127_free" class="main" type="free" />
      <geom name="body_127_board" class="body_board" />
      <geom name="body_127_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_127_front_handle" class="body_front" />
      <geom name="body_127_rear_handle" class="body_rear" />
      <site name="body_127_front" class="body_front" />
      <site name="body_127_rear" class="body_rear" />
    </body>
    <body name="body_128" childclass="body" pos="-213.235 0 0">
      <joint name="body_128_free" class="main" type="free" />
      <geom name="body_128_board" class="body_board" />
      <geom name="body_128_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_128_front_handle" class="body_front" />
      <geom name="body_128_rear_handle" class="body_rear" />
      <site name="body_128_front" class="body_front" />
      <site name="body_128_rear" class="body_rear" />
    </body>
    <body name="body_129" childclass="body" pos="-214.885 0 0">
      <joint name="body_129_free" class="main" type="free" />
      <geom name="body_129_board" class="body_board" />
      <geom name="body_129_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_129_front_handle" class="body_front" />
      <geom name="body_129_rear_handle" class="body_rear" />
      <site name="body_129_front" class="body_front" />
      <site name="body_129_rear" class="body_rear" />
    </body>
    <body name="body_130" childclass="body" pos="-216.535 0 0">
      <joint name="body_130_free" class="main" type="free" />
      <geom name="body_130_board" class="body_board" />
      <geom name="body_130_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_130_front_handle" class="body_front" />
      <geom name="body_130_rear_handle" class="body_rear" />
      <site name="body_130_front" class="body_front" />
      <site name="body_130_rear" class="body_rear" />
    </body>
    <body name="body_131" childclass="body" pos="-218.185 0 0">
      <joint name="body_131_free" class="main" type="free" />
      <geom name="body_131_board" class="body_board" />
      <geom name="body_131_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_131_front_handle" class="body_front" />
      <geom name="body_131_rear_handle" class="body_rear" />
      <site name="body_131_front" class="body_front" />
      <site name="body_131_rear" class="body_rear" />
    </body>
    <body name="body_132" childclass="body" pos="-219.835 0 0">
      <joint name="body_132_free" class="main" type="free" />
      <geom name="body_132_board" class="body_board" />
      <geom name="body_132_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_132_front_handle" class="body_front" />
      <geom name="body_132_rear_handle" class="body_rear" />
      <site name="body_132_front" class="body_front" />
      <site name="body_132_rear" class="body_rear" />
    </body>
    <body name="body_133" childclass="body" pos="-221.485 0 0">
      <joint name="body_133_free" class="main" type="free" />
      <geom name="body_133_board" class="body_board" />
      <geom name="body_133_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_133_front_handle" class="body_front" />
      <geom name="body_133_rear_handle" class="body_rear" />
      <site name="body_133_front" class="body_front" />
      <site name="body_133_rear" class="body_rear" />
    </body>
    <body name="body_134" childclass="body" pos="-223.135 0 0">
      <joint name="body_134_free" class="main" type="free" />
      <geom name="body_134_board" class="body_board" />
      <geom name="body_134_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_134_front_handle" class="body_front" />
      <geom name="body_134_rear_handle" class="body_rear" />
      <site name="body_134_front" class="body_front" />
      <site name="body_134_rear" class="body_rear" />
    </body>
    <body name="body_135" childclass="body" pos="-224.785 0 0">
      <joint name="body_135_free" class="main" type="free" />
      <geom name="body_135_board" class="body_board" />
      <geom name="body_135_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_135_front_handle" class="body_front" />
      <geom name="body_135_rear_handle" class="body_rear" />
      <site name="body_135_front" class="body_front" />
      <site name="body_135_rear" class="body_rear" />
    </body>
    <body name="body_136" childclass="body" pos="-226.435 0 0">
      <joint name="body_136_free" class="main" type="free" />
      <geom name="body_136_board" class="body_board" />
      <geom name="body_136_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_136_front_handle" class="body_front" />
      <geom name="body_136_rear_handle" class="body_rear" />
      <site name="body_136_front" class="body_front" />
      <site name="body_136_rear" class="body_rear" />
    </body>
    <body name="body_137" childclass="body" pos="-228.085 0 0">
      <joint name="body_137_free" class="main" type="free" />
      <geom name="body_137_board" class="body_board" />
      <geom name="body_137_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_137_front_handle" class="body_front" />
      <geom name="body_137_rear_handle" class="body_rear" />
      <site name="body_137_front" class="body_front" />
      <site name="body_137_rear" class="body_rear" />
    </body>
    <body name="body_138" childclass="body" pos="-229.735 0 0">
      <joint name="body_138_free" class="main" type="free" />
      <geom name="body_138_board" class="body_board" />
      <geom name="body_138_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_138_front_handle" class="body_front" />
      <geom name="body_138_rear_handle" class="body_rear" />
      <site name="body_138_front" class="body_front" />
      <site name="body_138_rear" class="body_rear" />
    </body>
    <body name="body_139" childclass="body" pos="-231.385 0 0">
      <joint name="body_139_free" class="main" type="free" />
      <geom name="body_139_board" class="body_board" />
      <geom name="body_139_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_139_front_handle" class="body_front" />
      <geom name="body_139_rear_handle" class="body_rear" />
      <site name="body_139_front" class="body_front" />
      <site name="body_139_rear" class="body_rear" />
    </body>
    <body name="body_140" childclass="body" pos="-233.035 0 0">
      <joint name="body_140_free" class="main" type="free" />
      <geom name="body_140_board" class="body_board" />
      <geom name="body_140_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_140_front_handle" class="body_front" />
      <geom name="body_140_rear_handle" class="body_rear" />
      <site name="body_140_front" class="body_front" />
      <site name="body_140_rear" class="body_rear" />
    </body>
    <body name="body_141" childclass="body" pos="-234.685 0 0">
      <joint name="body_141_free" class="main" type="free" />
      <geom name="body_141_board" class="body_board" />
      <geom name="body_141_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_141_front_handle" class="body_front" />
      <geom name="body_141_rear_handle" class="body_rear" />
      <site name="body_141_front" class="body_front" />
      <site name="body_141_rear" class="body_rear" />
    </body>
    <body name="body_142" childclass="body" pos="-236.335 0 0">
      <joint name="body_142_free" class="main" type="free" />
      <geom name="body_142_board" class="body_board" />
      <geom name="body_142_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_142_front_handle" class="body_front" />
      <geom name="body_142_rear_handle" class="body_rear" />
      <site name="body_142_front" class="body_front" />
      <site name="body_142_rear" class="body_rear" />
    </body>
    <body name="body_143" childclass="body" pos="-237.985 0 0">
      <joint name="body_143_free" class="main" type="free" />
      <geom name="body_143_board" class="body_board" />
      <geom name="body_143_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_143_front_handle" class="body_front" />
      <geom name="body_143_rear_handle" class="body_rear" />
      <site name="body_143_front" class="body_front" />
      <site name="body_143_rear" class="body_rear" />
    </body>
    <body name="body_144" childclass="body" pos="-239.635 0 0">
      <joint name="body_144_free" class="main" type="free" />
      <geom name="body_144_board" class="body_board" />
      <geom name="body_144_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_144_front_handle" class="body_front" />
      <geom name="body_144_rear_handle" class="body_rear" />
      <site name="body_144_front" class="body_front" />
      <site name="body_144_rear" class="body_rear" />
    </body>
    <body name="body_145" childclass="body" pos="-241.285 0 0">
      <joint name="body_145_free" class="main" type="free" />
      <geom name="body_145_board" class="body_board" />
      <geom name="body_145_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_145_front_handle" class="body_front" />
      <geom name="body_145_rear_handle" class="body_rear" />
      <site name="body_145_front" class="body_front" />
      <site name="body_145_rear" class="body_rear" />
    </body>
    <body name="body_146" childclass="body" pos="-242.935 0 0">
      <joint name="body_146_free" class="main" type="free" />
      <geom name="body_146_board" class="body_board" />
      <geom name="body_146_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_146_front_handle" class="body_front" />
      <geom name="body_146_rear_handle" class="body_rear" />
      <site name="body_146_front" class="body_front" />
      <site name="body_146_rear" class="body_rear" />
    </body>
    <body name="body_147" childclass="body" pos="-244.585 0 0">
      <joint name="body_147_free" class="main" type="free" />
      <geom name="body_147_board" class="body_board" />
      <geom name="body_147_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_147_front_handle" class="body_front" />
      <geom name="body_147_rear_handle" class="body_rear" />
      <site name="body_147_front" class="body_front" />
      <site name="body_147_rear" class="body_rear" />
    </body>
    <body name="body_148" childclass="body" pos="-246.235 0 0">
      <joint name="body_148_free" class="main" type="free" />
      <geom name="body_148_board" class="body_board" />
      <geom name="body_148_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_148_front_handle" class="body_front" />
      <geom name="body_148_rear_handle" class="body_rear" />
      <site name="body_148_front" class="body_front" />
      <site name="body_148_rear" class="body_rear" />
    </body>
    <body name="body_149" childclass="body" pos="-247.885 0 0">
      <joint name="body_149_free" class="main" type="free" />
      <geom name="body_149_board" class="body_board" />
      <geom name="body_149_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_149_front_handle" class="body_front" />
      <geom name="body_149_rear_handle" class="body_rear" />
      <site name="body_149_front" class="body_front" />
      <site name="body_149_rear" class="body_rear" />
    </body>
    <body name="body_150" childclass="body" pos="-249.535 0 0">
      <joint name="body_150_free" class="main" type="free" />
      <geom name="body_150_board" class="body_board" />
      <geom name="body_150_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_150_front_handle" class="body_front" />
      <geom name="body_150_rear_handle" class="body_rear" />
      <site name="body_150_front" class="body_front" />
      <site name="body_150_rear" class="body_rear" />
    </body>
    <body name="body_151" childclass="body" pos="-251.185 0 0">
      <joint name="body_151_free" class="main" type="free" />
      <geom name="body_151_board" class="body_board" />
      <geom name="body_151_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_151_front_handle" class="body_front" />
      <geom name="body_151_rear_handle" class="body_rear" />
      <site name="body_151_front" class="body_front" />
      <site name="body_151_rear" class="body_rear" />
    </body>
    <body name="body_152" childclass="body" pos="-252.835 0 0">
      <joint name="body_152_free" class="main" type="free" />
      <geom name="body_152_board" class="body_board" />
      <geom name="body_152_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_152_front_handle" class="body_front" />
      <geom name="body_152_rear_handle" class="body_rear" />
      <site name="body_152_front" class="body_front" />
      <site name="body_152_rear" class="body_rear" />
    </body>
    <body name="body_153" childclass="body" pos="-254.485 0 0">
      <joint name="body_153_free" class="main" type="free" />
      <geom name="body_153_board" class="body_board" />
      <geom name="body_153_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_153_front_handle" class="body_front" />
      <geom name="body_153_rear_handle" class="body_rear" />
      <site name="body_153_front" class="body_front" />
      <site name="body_153_rear" class="body_rear" />
    </body>
    <body name="body_154" childclass="body" pos="-256.135 0 0">
      <joint name="body_154_free" class="main" type="free" />
      <geom name="body_154_board" class="body_board" />
      <geom name="body_154_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_154_front_handle" class="body_front" />
      <geom name="body_154_rear_handle" class="body_rear" />
      <site name="body_154_front" class="body_front" />
      <site name="body_154_rear" class="body_rear" />
    </body>
    <body name="body_155" childclass="body" pos="-257.785 0 0">
      <joint name="body_155_free" class="main" type="free" />
      <geom name="body_155_board" class="body_board" />
      <geom name="body_155_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_155_front_handle" class="body_front" />
      <geom name="body_155_rear_handle" class="body_rear" />
      <site name="body_155_front" class="body_front" />
      <site name="body_155_rear" class="body_rear" />
    </body>
    <body name="body_156" childclass="body" pos="-259.435 0 0">
      <joint name="body_156_free" class="main" type="free" />
      <geom name="body_156_board" class="body_board" />
      <geom name="body_156_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_156_front_handle" class="body_front" />
      <geom name="body_156_rear_handle" class="body_rear" />
      <site name="body_156_front" class="body_front" />
      <site name="body_156_rear" class="body_rear" />
    </body>
    <body name="body_157" childclass="body" pos="-261.085 0 0">
      <joint name="body_157_free" class="main" type="free" />
      <geom name="body_157_board" class="body_board" />
      <geom name="body_157_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_157_front_handle" class="body_front" />
      <geom name="body_157_rear_handle" class="body_rear" />
      <site name="body_157_front" class="body_front" />
      <site name="body_157_rear" class="body_rear" />
    </body>
    <body name="body_158" childclass="body" pos="-262.735 0 0">
      <joint name="body_158_free" class="main" type="free" />
      <geom name="body_158_board" class="body_board" />
      <geom name="body_158_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_158_front_handle" class="body_front" />
      <geom name="body_158_rear_handle" class="body_rear" />
      <site name="body_158_front" class="body_front" />
      <site name="body_158_rear" class="body_rear" />
    </body>
    <body name="body_159" childclass="body" pos="-264.385 0 0">
      <joint name="body_159_free" class="main" type="free" />
      <geom name="body_159_board" class="body_board" />
      <geom name="body_159_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_159_front_handle" class="body_front" />
      <geom name="body_159_rear_handle" class="body_rear" />
      <site name="body_159_front" class="body_front" />
      <site name="body_159_rear" class="body_rear" />
    </body>
    <body name="body_160" childclass="body" pos="-266.035 0 0">
      <joint name="body_160_free" class="main" type="free" />
      <geom name="body_160_board" class="body_board" />
      <geom name="body_160_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_160_front_handle" class="body_front" />
      <geom name="body_160_rear_handle" class="body_rear" />
      <site name="body_160_front" class="body_front" />
      <site name="body_160_rear" class="body_rear" />
    </body>
    <body name="body_161" childclass="body" pos="-267.685 0 0">
      <joint name="body_161_free" class="main" type="free" />
      <geom name="body_161_board" class="body_board" />
      <geom name="body_161_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_161_front_handle" class="body_front" />
      <geom name="body_161_rear_handle" class="body_rear" />
      <site name="body_161_front" class="body_front" />
      <site name="body_161_rear" class="body_rear" />
    </body>
    <body name="body_162" childclass="body" pos="-269.335 0 0">
      <joint name="body_162_free" class="main" type="free" />
      <geom name="body_162_board" class="body_board" />
      <geom name="body_162_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_162_front_handle" class="body_front" />
      <geom name="body_162_rear_handle" class="body_rear" />
      <site name="body_162_front" class="body_front" />
      <site name="body_162_rear" class="body_rear" />
    </body>
    <body name="body_163" childclass="body" pos="-270.985 0 0">
      <joint name="body_163_free" class="main" type="free" />
      <geom name="body_163_board" class="body_board" />
      <geom name="body_163_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_163_front_handle" class="body_front" />
      <geom name="body_163_rear_handle" class="body_rear" />
      <site name="body_163_front" class="body_front" />
      <site name="body_163_rear" class="body_rear" />
    </body>
    <body name="body_164" childclass="body" pos="-272.635 0 0">
      <joint name="body_164_free" class="main" type="free" />
      <geom name="body_164_board" class="body_board" />
      <geom name="body_164_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_164_front_handle" class="body_front" />
      <geom name="body_164_rear_handle" class="body_rear" />
      <site name="body_164_front" class="body_front" />
      <site name="body_164_rear" class="body_rear" />
    </body>
    <body name="body_165" childclass="body" pos="-274.285 0 0">
      <joint name="body_165_free" class="main" type="free" />
      <geom name="body_165_board" class="body_board" />
      <geom name="body_165_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_165_front_handle" class="body_front" />
      <geom name="body_165_rear_handle" class="body_rear" />
      <site name="body_165_front" class="body_front" />
      <site name="body_165_rear" class="body_rear" />
    </body>
    <body name="body_166" childclass="body" pos="-275.935 0 0">
      <joint name="body_166_free" class="main" type="free" />
      <geom name="body_166_board" class="body_board" />
      <geom name="body_166_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_166_front_handle" class="body_front" />
      <geom name="body_166_rear_handle" class="body_rear" />
      <site name="body_166_front" class="body_front" />
      <site name="body_166_rear" class="body_rear" />
    </body>
    <body name="body_167" childclass="body" pos="-277.585 0 0">
      <joint name="body_167_free" class="main" type="free" />
      <geom name="body_167_board" class="body_board" />
      <geom name="body_167_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_167_front_handle" class="body_front" />
      <geom name="body_167_rear_handle" class="body_rear" />
      <site name="body_167_front" class="body_front" />
      <site name="body_167_rear" class="body_rear" />
    </body>
    <body name="body_168" childclass="body" pos="-279.235 0 0">
      <joint name="body_168_free" class="main" type="free" />
      <geom name="body_168_board" class="body_board" />
      <geom name="body_168_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_168_front_handle" class="body_front" />
      <geom name="body_168_rear_handle" class="body_rear" />
      <site name="body_168_front" class="body_front" />
      <site name="body_168_rear" class="body_rear" />
    </body>
    <body name="body_169" childclass="body" pos="-280.885 0 0">
      <joint name="body_169_free" class="main" type="free" />
      <geom name="body_169_board" class="body_board" />
      <geom name="body_169_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_169_front_handle" class="body_front" />
      <geom name="body_169_rear_handle" class="body_rear" />
      <site name="body_169_front" class="body_front" />
      <site name="body_169_rear" class="body_rear" />
    </body>
    <body name="body_170" childclass="body" pos="-282.535 0 0">
      <joint name="body_170_free" class="main" type="free" />
      <geom name="body_170_board" class="body_board" />
      <geom name="body_170_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_170_front_handle" class="body_front" />
      <geom name="body_170_rear_handle" class="body_rear" />
      <site name="body_170_front" class="body_front" />
      <site name="body_170_rear" class="body_rear" />
    </body>
    <body name="body_171" childclass="body" pos="-284.185 0 0">
      <joint name="body_171_free" class="main" type="free" />
      <geom name="body_171_board" class="body_board" />
      <geom name="body_171_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_171_front_handle" class="body_front" />
      <geom name="body_171_rear_handle" class="body_rear" />
      <site name="body_171_front" class="body_front" />
      <site name="body_171_rear" class="body_rear" />
    </body>
    <body name="body_172" childclass="body" pos="-285.835 0 0">
      <joint name="body_172_free" class="main" type="free" />
      <geom name="body_172_board" class="body_board" />
      <geom name="body_172_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_172_front_handle" class="body_front" />
      <geom name="body_172_rear_handle" class="body_rear" />
      <site name="body_172_front" class="body_front" />
      <site name="body_172_rear" class="body_rear" />
    </body>
    <body name="body_173" childclass="body" pos="-287.485 0 0">
      <joint name="body_173_free" class="main" type="free" />
      <geom name="body_173_board" class="body_board" />
      <geom name="body_173_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_173_front_handle" class="body_front" />
      <geom name="body_173_rear_handle" class="body_rear" />
      <site name="body_173_front" class="body_front" />
      <site name="body_173_rear" class="body_rear" />
    </body>
    <body name="body_174" childclass="body" pos="-289.135 0 0">
      <joint name="body_174_free" class="main" type="free" />
      <geom name="body_174_board" class="body_board" />
      <geom name="body_174_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_174_front_handle" class="body_front" />
      <geom name="body_174_rear_handle" class="body_rear" />
      <site name="body_174_front" class="body_front" />
      <site name="body_174_rear" class="body_rear" />
    </body>
    <body name="body_175" childclass="body" pos="-290.785 0 0">
      <joint name="body_175_free" class="main" type="free" />
      <geom name="body_175_board" class="body_board" />
      <geom name="body_175_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_175_front_handle" class="body_front" />
      <geom name="body_175_rear_handle" class="body_rear" />
      <site name="body_175_front" class="body_front" />
      <site name="body_175_rear" class="body_rear" />
    </body>
    <body name="body_176" childclass="body" pos="-292.435 0 0">
      <joint name="body_176_free" class="main" type="free" />
      <geom name="body_176_board" class="body_board" />
      <geom name="body_176_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_176_front_handle" class="body_front" />
      <geom name="body_176_rear_handle" class="body_rear" />
      <site name="body_176_front" class="body_front" />
      <site name="body_176_rear" class="body_rear" />
    </body>
    <body name="body_177" childclass="body" pos="-294.085 0 0">
      <joint name="body_177_free" class="main" type="free" />
      <geom name="body_177_board" class="body_board" />
      <geom name="body_177_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_177_front_handle" class="body_front" />
      <geom name="body_177_rear_handle" class="body_rear" />
      <site name="body_177_front" class="body_front" />
      <site name="body_177_rear" class="body_rear" />
    </body>
    <body name="body_178" childclass="body" pos="-295.735 0 0">
      <joint name="body_178_free" class="main" type="free" />
      <geom name="body_178_board" class="body_board" />
      <geom name="body_178_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_178_front_handle" class="body_front" />
      <geom name="body_178_rear_handle" class="body_rear" />
      <site name="body_178_front" class="body_front" />
      <site name="body_178_rear" class="body_rear" />
    </body>
    <body name="body_179" childclass="body" pos="-297.385 0 0">
      <joint name="body_179_free" class="main" type="free" />
      <geom name="body_179_board" class="body_board" />
      <geom name="body_179_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_179_front_handle" class="body_front" />
      <geom name="body_179_rear_handle" class="body_rear" />
      <site name="body_179_front" class="body_front" />
      <site name="body_179_rear" class="body_rear" />
    </body>
    <body name="body_180" childclass="body" pos="-299.035 0 0">
      <joint name="body_180_free" class="main" type="free" />
      <geom name="body_180_board" class="body_board" />
      <geom name="body_180_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_180_front_handle" class="body_front" />
      <geom name="body_180_rear_handle" class="body_rear" />
      <site name="body_180_front" class="body_front" />
      <site name="body_180_rear" class="body_rear" />
    </body>
    <body name="body_181" childclass="body" pos="-300.685 0 0">
      <joint name="body_181_free" class="main" type="free" />
      <geom name="body_181_board" class="body_board" />
      <geom name="body_181_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_181_front_handle" class="body_front" />
      <geom name="body_181_rear_handle" class="body_rear" />
      <site name="body_181_front" class="body_front" />
      <site name="body_181_rear" class="body_rear" />
    </body>
    <body name="body_182" childclass="body" pos="-302.335 0 0">
      <joint name="body_182_free" class="main" type="free" />
      <geom name="body_182_board" class="body_board" />
      <geom name="body_182_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_182_front_handle" class="body_front" />
      <geom name="body_182_rear_handle" class="body_rear" />
      <site name="body_182_front" class="body_front" />
      <site name="body_182_rear" class="body_rear" />
    </body>
    <body name="body_183" childclass="body" pos="-303.985 0 0">
      <joint name="body_183_free" class="main" type="free" />
      <geom name="body_183_board" class="body_board" />
      <geom name="body_183_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_183_front_handle" class="body_front" />
      <geom name="body_183_rear_handle" class="body_rear" />
      <site name="body_183_front" class="body_front" />
      <site name="body_183_rear" class="body_rear" />
    </body>
    <body name="body_184" childclass="body" pos="-305.635 0 0">
      <joint name="body_184_free" class="main" type="free" />
      <geom name="body_184_board" class="body_board" />
      <geom name="body_184_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_184_front_handle" class="body_front" />
      <geom name="body_184_rear_handle" class="body_rear" />
      <site name="body_184_front" class="body_front" />
      <site name="body_184_rear" class="body_rear" />
    </body>
    <body name="body_185" childclass="body" pos="-307.285 0 0">
      <joint name="body_185_free" class="main" type="free" />
      <geom name="body_185_board" class="body_board" />
      <geom name="body_185_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_185_front_handle" class="body_front" />
      <geom name="body_185_rear_handle" class="body_rear" />
      <site name="body_185_front" class="body_front" />
      <site name="body_185_rear" class="body_rear" />
    </body>
    <body name="body_186" childclass="body" pos="-308.935 0 0">
      <joint name="body_186_free" class="main" type="free" />
      <geom name="body_186_board" class="body_board" />
      <geom name="body_186_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_186_front_handle" class="body_front" />
      <geom name="body_186_rear_handle" class="body_rear" />
      <site name="body_186_front" class="body_front" />
      <site name="body_186_rear" class="body_rear" />
    </body>
    <body name="body_187" childclass="body" pos="-310.585 0 0">
      <joint name="body_187_free" class="main" type="free" />
      <geom name="body_187_board" class="body_board" />
      <geom name="body_187_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_187_front_handle" class="body_front" />
      <geom name="body_187_rear_handle" class="body_rear" />
      <site name="body_187_front" class="body_front" />
      <site name="body_187_rear" class="body_rear" />
    </body>
    <body name="body_188" childclass="body" pos="-312.235 0 0">
      <joint name="body_188_free" class="main" type="free" />
      <geom name="body_188_board" class="body_board" />
      <geom name="body_188_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_188_front_handle" class="body_front" />
      <geom name="body_188_rear_handle" class="body_rear" />
      <site name="body_188_front" class="body_front" />
      <site name="body_188_rear" class="body_rear" />
    </body>
    <body name="body_189" childclass="body" pos="-313.885 0 0">
      <joint name="body_189_free" class="main" type="free" />
      <geom name="body_189_board" class="body_board" />
      <geom name="body_189_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_189_front_handle" class="body_front" />
      <geom name="body_189_rear_handle" class="body_rear" />
      <site name="body_189_front" class="body_front" />
      <site name="body_189_rear" class="body_rear" />
    </body>
    <body name="body_190" childclass="body" pos="-315.535 0 0">
      <joint name="body_190_free" class="main" type="free" />
      <geom name="body_190_board" class="body_board" />
      <geom name="body_190_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_190_front_handle" class="body_front" />
      <geom name="body_190_rear_handle" class="body_rear" />
      <site name="body_190_front" class="body_front" />
      <site name="body_190_rear" class="body_rear" />
    </body>
    <body name="body_191" childclass="body" pos="-317.185 0 0">
      <joint name="body_191_free" class="main" type="free" />
      <geom name="body_191_board" class="body_board" />
      <geom name="body_191_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_191_front_handle" class="body_front" />
      <geom name="body_191_rear_handle" class="body_rear" />
      <site name="body_191_front" class="body_front" />
      <site name="body_191_rear" class="body_rear" />
    </body>
    <body name="body_192" childclass="body" pos="-318.835 0 0">
      <joint name="body_192_free" class="main" type="free" />
      <geom name="body_192_board" class="body_board" />
      <geom name="body_192_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_192_front_handle" class="body_front" />
      <geom name="body_192_rear_handle" class="body_rear" />
      <site name="body_192_front" class="body_front" />
      <site name="body_192_rear" class="body_rear" />
    </body>
    <body name="body_193" childclass="body" pos="-320.485 0 0">
      <joint name="body_193_free" class="main" type="free" />
      <geom name="body_193_board" class="body_board" />
      <geom name="body_193_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_193_front_handle" class="body_front" />
      <geom name="body_193_rear_handle" class="body_rear" />
      <site name="body_193_front" class="body_front" />
      <site name="body_193_rear" class="body_rear" />
    </body>
    <body name="body_194" childclass="body" pos="-322.135 0 0">
      <joint name="body_194_free" class="main" type="free" />
      <geom name="body_194_board" class="body_board" />
      <geom name="body_194_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_194_front_handle" class="body_front" />
      <geom name="body_194_rear_handle" class="body_rear" />
      <site name="body_194_front" class="body_front" />
      <site name="body_194_rear" class="body_rear" />
    </body>
    <body name="body_195" childclass="body" pos="-323.785 0 0">
      <joint name="body_195_free" class="main" type="free" />
      <geom name="body_195_board" class="body_board" />
      <geom name="body_195_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_195_front_handle" class="body_front" />
      <geom name="body_195_rear_handle" class="body_rear" />
      <site name="body_195_front" class="body_front" />
      <site name="body_195_rear" class="body_rear" />
    </body>
    <body name="body_196" childclass="body" pos="-325.435 0 0">
      <joint name="body_196_free" class="main" type="free" />
      <geom name="body_196_board" class="body_board" />
      <geom name="body_196_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_196_front_handle" class="body_front" />
      <geom name="body_196_rear_handle" class="body_rear" />
      <site name="body_196_front" class="body_front" />
      <site name="body_196_rear" class="body_rear" />
    </body>
    <body name="body_197" childclass="body" pos="-327.085 0 0">
      <joint name="body_197_free" class="main" type="free" />
      <geom name="body_197_board" class="body_board" />
      <geom name="body_197_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_197_front_handle" class="body_front" />
      <geom name="body_197_rear_handle" class="body_rear" />
      <site name="body_197_front" class="body_front" />
      <site name="body_197_rear" class="body_rear" />
    </body>
    <body name="body_198" childclass="body" pos="-328.735 0 0">
      <joint name="body_198_free" class="main" type="free" />
      <geom name="body_198_board" class="body_board" />
      <geom name="body_198_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_198_front_handle" class="body_front" />
      <geom name="body_198_rear_handle" class="body_rear" />
      <site name="body_198_front" class="body_front" />
      <site name="body_198_rear" class="body_rear" />
    </body>
    <body name="body_199" childclass="body" pos="-330.385 0 0">
      <joint name="body_199_free" class="main" type="free" />
      <geom name="body_199_board" class="body_board" />
      <geom name="body_199_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_199_front_handle" class="body_front" />
      <geom name="body_199_rear_handle" class="body_rear" />
      <site name="body_199_front" class="body_front" />
      <site name="body_199_rear" class="body_rear" />
    </body>
    <body name="body_200" childclass="body" pos="-332.035 0 0">
      <joint name="body_200_free" class="main" type="free" />
      <geom name="body_200_board" class="body_board" />
      <geom name="body_200_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_200_front_handle" class="body_front" />
      <geom name="body_200_rear_handle" class="body_rear" />
      <site name="body_200_front" class="body_front" />
      <site name="body_200_rear" class="body_rear" />
    </body>
    <body name="body_201" childclass="body" pos="-333.685 0 0">
      <joint name="body_201_free" class="main" type="free" />
      <geom name="body_201_board" class="body_board" />
      <geom name="body_201_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_201_front_handle" class="body_front" />
      <geom name="body_201_rear_handle" class="body_rear" />
      <site name="body_201_front" class="body_front" />
      <site name="body_201_rear" class="body_rear" />
    </body>
    <body name="body_202" childclass="body" pos="-335.335 0 0">
      <joint name="body_202_free" class="main" type="free" />
      <geom name="body_202_board" class="body_board" />
      <geom name="body_202_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_202_front_handle" class="body_front" />
      <geom name="body_202_rear_handle" class="body_rear" />
      <site name="body_202_front" class="body_front" />
      <site name="body_202_rear" class="body_rear" />
    </body>
    <body name="body_203" childclass="body" pos="-336.985 0 0">
      <joint name="body_203_free" class="main" type="free" />
      <geom name="body_203_board" class="body_board" />
      <geom name="body_203_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_203_front_handle" class="body_front" />
      <geom name="body_203_rear_handle" class="body_rear" />
      <site name="body_203_front" class="body_front" />
      <site name="body_203_rear" class="body_rear" />
    </body>
    <body name="body_204" childclass="body" pos="-338.635 0 0">
      <joint name="body_204_free" class="main" type="free" />
      <geom name="body_204_board" class="body_board" />
      <geom name="body_204_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_204_front_handle" class="body_front" />
      <geom name="body_204_rear_handle" class="body_rear" />
      <site name="body_204_front" class="body_front" />
      <site name="body_204_rear" class="body_rear" />
    </body>
    <body name="body_205" childclass="body" pos="-340.285 0 0">
      <joint name="body_205_free" class="main" type="free" />
      <geom name="body_205_board" class="body_board" />
      <geom name="body_205_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_205_front_handle" class="body_front" />
      <geom name="body_205_rear_handle" class="body_rear" />
      <site name="body_205_front" class="body_front" />
      <site name="body_205_rear" class="body_rear" />
    </body>
    <body name="body_206" childclass="body" pos="-341.935 0 0">
      <joint name="body_206_free" class="main" type="free" />
      <geom name="body_206_board" class="body_board" />
      <geom name="body_206_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_206_front_handle" class="body_front" />
      <geom name="body_206_rear_handle" class="body_rear" />
      <site name="body_206_front" class="body_front" />
      <site name="body_206_rear" class="body_rear" />
    </body>
    <body name="body_207" childclass="body" pos="-343.585 0 0">
      <joint name="body_207_free" class="main" type="free" />
      <geom name="body_207_board" class="body_board" />
      <geom name="body_207_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_207_front_handle" class="body_front" />
      <geom name="body_207_rear_handle" class="body_rear" />
      <site name="body_207_front" class="body_front" />
      <site name="body_207_rear" class="body_rear" />
    </body>
    <body name="body_208" childclass="body" pos="-345.235 0 0">
      <joint name="body_208_free" class="main" type="free" />
      <geom name="body_208_board" class="body_board" />
      <geom name="body_208_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_208_front_handle" class="body_front" />
      <geom name="body_208_rear_handle" class="body_rear" />
      <site name="body_208_front" class="body_front" />
      <site name="body_208_rear" class="body_rear" />
    </body>
    <body name="body_209" childclass="body" pos="-346.885 0 0">
      <joint name="body_209_free" class="main" type="free" />
      <geom name="body_209_board" class="body_board" />
      <geom name="body_209_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_209_front_handle" class="body_front" />
      <geom name="body_209_rear_handle" class="body_rear" />
      <site name="body_209_front" class="body_front" />
      <site name="body_209_rear" class="body_rear" />
    </body>
    <body name="body_210" childclass="body" pos="-348.535 0 0">
      <joint name="body_210_free" class="main" type="free" />
      <geom name="body_210_board" class="body_board" />
      <geom name="body_210_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_210_front_handle" class="body_front" />
      <geom name="body_210_rear_handle" class="body_rear" />
      <site name="body_210_front" class="body_front" />
      <site name="body_210_rear" class="body_rear" />
    </body>
    <body name="body_211" childclass="body" pos="-350.185 0 0">
      <joint name="body_211_free" class="main" type="free" />
      <geom name="body_211_board" class="body_board" />
      <geom name="body_211_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_211_front_handle" class="body_front" />
      <geom name="body_211_rear_handle" class="body_rear" />
      <site name="body_211_front" class="body_front" />
      <site name="body_211_rear" class="body_rear" />
    </body>
    <body name="body_212" childclass="body" pos="-351.835 0 0">
      <joint name="body_212_free" class="main" type="free" />
      <geom name="body_212_board" class="body_board" />
      <geom name="body_212_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_212_front_handle" class="body_front" />
      <geom name="body_212_rear_handle" class="body_rear" />
      <site name="body_212_front" class="body_front" />
      <site name="body_212_rear" class="body_rear" />
    </body>
    <body name="body_213" childclass="body" pos="-353.485 0 0">
      <joint name="body_213_free" class="main" type="free" />
      <geom name="body_213_board" class="body_board" />
      <geom name="body_213_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_213_front_handle" class="body_front" />
      <geom name="body_213_rear_handle" class="body_rear" />
      <site name="body_213_front" class="body_front" />
      <site name="body_213_rear" class="body_rear" />
    </body>
    <body name="body_214" childclass="body" pos="-355.135 0 0">
      <joint name="body_214_free" class="main" type="free" />
      <geom name="body_214_board" class="body_board" />
      <geom name="body_214_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_214_front_handle" class="body_front" />
      <geom name="body_214_rear_handle" class="body_rear" />
      <site name="body_214_front" class="body_front" />
      <site name="body_214_rear" class="body_rear" />
    </body>
    <body name="body_215" childclass="body" pos="-356.785 0 0">
      <joint name="body_215_free" class="main" type="free" />
      <geom name="body_215_board" class="body_board" />
      <geom name="body_215_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_215_front_handle" class="body_front" />
      <geom name="body_215_rear_handle" class="body_rear" />
      <site name="body_215_front" class="body_front" />
      <site name="body_215_rear" class="body_rear" />
    </body>
    <body name="body_216" childclass="body" pos="-358.435 0 0">
      <joint name="body_216_free" class="main" type="free" />
      <geom name="body_216_board" class="body_board" />
      <geom name="body_216_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_216_front_handle" class="body_front" />
      <geom name="body_216_rear_handle" class="body_rear" />
      <site name="body_216_front" class="body_front" />
      <site name="body_216_rear" class="body_rear" />
    </body>
    <body name="body_217" childclass="body" pos="-360.085 0 0">
      <joint name="body_217_free" class="main" type="free" />
      <geom name="body_217_board" class="body_board" />
      <geom name="body_217_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_217_front_handle" class="body_front" />
      <geom name="body_217_rear_handle" class="body_rear" />
      <site name="body_217_front" class="body_front" />
      <site name="body_217_rear" class="body_rear" />
    </body>
    <body name="body_218" childclass="body" pos="-361.735 0 0">
      <joint name="body_218_free" class="main" type="free" />
      <geom name="body_218_board" class="body_board" />
      <geom name="body_218_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_218_front_handle" class="body_front" />
      <geom name="body_218_rear_handle" class="body_rear" />
      <site name="body_218_front" class="body_front" />
      <site name="body_218_rear" class="body_rear" />
    </body>
    <body name="body_219" childclass="body" pos="-363.385 0 0">
      <joint name="body_219_free" class="main" type="free" />
      <geom name="body_219_board" class="body_board" />
      <geom name="body_219_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_219_front_handle" class="body_front" />
      <geom name="body_219_rear_handle" class="body_rear" />
      <site name="body_219_front" class="body_front" />
      <site name="body_219_rear" class="body_rear" />
    </body>
    <body name="body_220" childclass="body" pos="-365.035 0 0">
      <joint name="body_220_free" class="main" type="free" />
      <geom name="body_220_board" class="body_board" />
      <geom name="body_220_look" class="body_look" pos="0 0 0.5" />
      <geom name="body_220_front_handle" class="body_front" />
      <geom name="body_220_rear_handle" class="body_rear" />
      <site name="body_220_front" class="body_front" />
      <site name="body_220_rear" class="body_rear" />
    </body>
    <body name="body_221" childclass="body" pos="-366.685 0 0">
      <joint name="body_221_free" class="main" type="free" />
      <geom name="body_221_board" class="body_board" />
      <geom name="body_221_look" class="body_look" pos="0 0 0.55" />
      <geom name="body_221_front_handle" class="body_front" />
      <geom name="body_221_rear_handle" class="body_rear" />
      <site name="body_221_front" class="body_front" />
      <site name="body_221_rear" class="body_rear" />
    </body>
    <body name="tail" childclass="tail" pos="-368.335 0 0">
      <joint name="tail_free" class="main" type="free" />
      <geom name="tail_board" class="tail_board" />
      <geom name="tail_look" class="tail_look" pos="0 0 0.5" />
      <geom name="tail_front_handle" class="tail_front" />
      <geom name="tail_rear_handle" class="tail_rear" />
      <site name="tail_front" class="tail_front" />
      <site name="tail_rear" class="tail_rear" />
    </body>
    <body name="head_mocap" mocap="true">
      <site name="head_mocap_site" size="0.055" rgba="1 0 0 1" />
    </body>
  </worldbody>
  <contact>
    <exclude name="head_body_001_stacked" body1="head" body2="body_001" />
    <exclude name="body_001_body_002_stacked" body1="body_001" body2="body_002" />
    <exclude name="body_002_body_003_stacked" body1="body_002" body2="body_003" />
    <exclude name="body_003_body_004_stacked" body1="body_003" body2="body_004" />
    <exclude name="body_004_body_005_stacked" body1="body_004" body2="body_005" />
    <exclude name="body_005_body_006_stacked" body1="body_005" body2="body_006" />
    <exclude name="body_006_body_007_stacked" body1="body_006" body2="body_007" />
    <exclude name="body_007_body_008_stacked" body1="body_007" body2="body_008" />
    <exclude name="body_008_body_009_stacked" body1="body_008" body2="body_009" />
    <exclude name="body_009_body_010_stacked" body1="body_009" body2="body_010" />
    <exclude name="body_010_body_011_stacked" body1="body_010" body2="body_011" />
    <exclude name="body_011_body_012_stacked" body1="body_011" body2="body_012" />
    <exclude name="body_012_body_013_stacked" body1="body_012" body2="body_013" />
    <exclude name="body_013_body_014_stacked" body1="body_013" body2="body_014" />
    <exclude name="body_014_body_015_stacked" body1="body_014" body2="body_015" />
    <exclude name="body_015_body_016_stacked" body1="body_015" body2="body_016" />
    <exclude name="body_016_body_017_stacked" body1="body_016" body2="body_017" />
    <exclude name="body_017_body_018_stacked" body1="body_017" body2="body_018" />
    <exclude name="body_018_body_019_stacked" body1="body_018" body2="body_019" />
    <exclude name="body_019_body_020_stacked" body1="body_019" body2="body_020" />
    <exclude name="body_020_body_021_stacked" body1="body_020" body2="body_021" />
    <exclude name="body_021_body_022_stacked" body1="body_021" body2="body_022" />
    <exclude name="body_022_body_023_stacked" body1="body_022" body2="body_023" />
    <exclude name="body_023_body_024_stacked" body1="body_023" body2="body_024" />
    <exclude name="body_024_body_025_stacked" body1="body_024" body2="body_025" />
    <exclude name="body_025_body_026_stacked" body1="body_025" body2="body_026" />
    <exclude name="body_026_body_027_stacked" body1="body_026" body2="body_027" />
    <exclude name="body_027_body_028_stacked" body1="body_027" body2="body_028" />
    <exclude name="body_028_body_029_stacked" body1="body_028" body2="body_029" />
    <exclude name="body_029_body_030_stacked" body1="body_029" body2="body_030" />
    <exclude name="body_030_body_031_stacked" body1="body_030" body2="body_031" />
    <exclude name="body_031_body_032_stacked" body1="body_031" body2="body_032" />
    <exclude name="body_032_body_033_stacked" body1="body_032" body2="body_033" />
    <exclude name="body_033_body_034_stacked" body1="body_033" body2="body_034" />
    <exclude name="body_034_body_035_stacked" body1="body_034" body2="body_035" />
    <exclude name="body_035_body_036_stacked" body1="body_035" body2="body_036" />
    <exclude name="body_036_body_037_stacked" body1="body_036" body2="body_037" />
    <exclude name="body_037_body_038_stacked" body1="body_037" body2="body_038" />
    <exclude name="body_038_body_039_stacked" body1="body_038" body2="body_039" />
    <exclude name="body_039_body_040_stacked" body1="body_039" body2="body_040" />
    <exclude name="body_040_body_041_stacked" body1="body_040" body2="body_041" />
    <exclude name="body_041_body_042_stacked" body1="body_041" body2="body_042" />
    <exclude name="body_042_body_043_stacked" body1="body_042" body2="body_043" />
    <exclude name="body_043_body_044_stacked" body1="body_043" body2="body_044" />
    <exclude name="body_044_body_045_stacked" body1="body_044" body2="body_045" />
    <exclude name="body_045_body_046_stacked" body1="body_045" body2="body_046" />
    <exclude name="body_046_body_047_stacked" body1="body_046" body2="body_047" />
    <exclude name="body_047_body_048_stacked" body1="body_047" body2="body_048" />
    <exclude name="body_048_body_049_stacked" body1="body_048" body2="body_049" />
    <exclude name="body_049_body_050_stacked" body1="body_049" body2="body_050" />
    <exclude name="body_050_body_051_stacked" body1="body_050" body2="body_051" />
    <exclude name="body_051_body_052_stacked" body1="body_051" body2="body_052" />
    <exclude name="body_052_body_053_stacked" body1="body_052" body2="body_053" />
    <exclude name="body_053_body_054_stacked" body1="body_053" body2="body_054" />
    <exclude name="body_054_body_055_stacked" body1="body_054" body2="body_055" />
    <exclude name="body_055_body_056_stacked" body1="body_055" body2="body_056" />
    <exclude name="body_056_body_057_stacked" body1="body_056" body2="body_057" />
    <exclude name="body_057_body_058_stacked" body1="body_057" body2="body_058" />
    <exclude name="body_058_body_059_stacked" body1="body_058" body2="body_059" />
    <exclude name="body_059_body_060_stacked" body1="body_059" body2="body_060" />
    <exclude name="body_060_body_061_stacked" body1="body_060" body2="body_061" />
    <exclude name="body_061_body_062_stacked" body1="body_061" body2="body_062" />
    <exclude name="body_062_body_063_stacked" body1="body_062" body2="body_063" />
    <exclude name="body_063_body_064_stacked" body1="body_063" body2="body_064" />
    <exclude name="body_064_body_065_stacked" body1="body_064" body2="body_065" />
    <exclude name="body_065_body_066_stacked" body1="body_065" body2="body_066" />
    <exclude name="body_066_body_067_stacked" body1="body_066" body2="body_067" />
    <exclude name="body_067_body_068_stacked" body1="body_067" body2="body_068" />
    <exclude name="body_068_body_069_stacked" body1="body_068" body2="body_069" />
    <exclude name="body_069_body_070_stacked" body1="body_069" body2="body_070" />
    <exclude name="body_070_body_071_stacked" body1="body_070" body2="body_071" />
    <exclude name="body_071_body_072_stacked" body1="body_071" body2="body_072" />
    <exclude name="body_072_body_073_stacked" body1="body_072" body2="body_073" />
    <exclude name="body_073_body_074_stacked" body1="body_073" body2="body_074" />
    <exclude name="body_074_body_075_stacked" body1="body_074" body2="body_075" />
    <exclude name="body_075_body_076_stacked" body1="body_075" body2="body_076" />
    <exclude name="body_076_body_077_stacked" body1="body_076" body2="body_077" />
    <exclude name="body_077_body_078_stacked" body1="body_077" body2="body_078" />
    <exclude name="body_078_body_079_stacked" body1="body_078" body2="body_079" />
    <exclude name="body_079_body_080_stacked" body1="body_079" body2="body_080" />
    <exclude name="body_080_body_081_stacked" body1="body_080" body2="body_081" />
    <exclude name="body_081_body_082_stacked" body1="body_081" body2="body_082" />
    <exclude name="body_082_body_083_stacked" body1="body_082" body2="body_083" />
    <exclude name="body_083_body_084_stacked" body1="body_083" body2="body_084" />
    <exclude name="body_084_body_085_stacked" body1="body_084" body2="body_085" />
    <exclude name="body_085_body_086_stacked" body1="body_085" body2="body_086" />
    <exclude name="body_086_body_087_stacked" body1="body_086" body2="body_087" />
    <exclude name="body_087_body_088_stacked" body1="body_087" body2="body_088" />
    <exclude name="body_088_body_089_stacked" body1="body_088" body2="body_089" />
    <exclude name="body_089_body_090_stacked" body1="body_089" body2="body_090" />
    <exclude name="body_090_body_091_stacked" body1="body_090" body2="body_091" />
    <exclude name="body_091_body_092_stacked" body1="body_091" body2="body_092" />
    <exclude name="body_092_body_093_stacked" body1="body_092" body2="body_093" />
    <exclude name="body_093_body_094_stacked" body1="body_093" body2="body_094" />
    <exclude name="body_094_body_095_stacked" body1="body_094" body2="body_095" />
    <exclude name="body_095_body_096_stacked" body1="body_095" body2="body_096" />
    <exclude name="body_096_body_097_stacked" body1="body_096" body2="body_097" />
    <exclude name="body_097_body_098_stacked" body1="body_097" body2="body_098" />
    <exclude name="body_098_body_099_stacked" body1="body_098" body2="body_099" />
    <exclude name="body_099_body_100_stacked" body1="body_099" body2="body_100" />
    <exclude name="body_100_body_101_stacked" body1="body_100" body2="body_101" />
    <exclude name="body_101_body_102_stacked" body1="body_101" body2="body_102" />
    <exclude name="body_102_body_103_stacked" body1="body_102" body2="body_103" />
    <exclude name="body_103_body_104_stacked" body1="body_103" body2="body_104" />
    <exclude name="body_104_body_105_stacked" body1="body_104" body2="body_105" />
    <exclude name="body_105_body_106_stacked" body1="body_105" body2="body_106" />
    <exclude name="body_106_body_107_stacked" body1="body_106" body2="body_107" />
    <exclude name="body_107_body_108_stacked" body1="body_107" body2="body_108" />
    <exclude name="body_108_body_109_stacked" body1="body_108" body2="body_109" />
    <exclude name="body_109_body_110_stacked" body1="body_109" body2="body_110" />
    <exclude name="body_110_body_111_stacked" body1="body_110" body2="body_111" />
    <exclude name="body_111_body_112_stacked" body1="body_111" body2="body_112" />
    <exclude name="body_112_body_113_stacked" body1="body_112" body2="body_113" />
    <exclude name="body_113_body_114_stacked" body1="body_113" body2="body_114" />
    <exclude name="body_114_body_115_stacked" body1="body_114" body2="body_115" />
    <exclude name="body_115_body_116_stacked" body1="body_115" body2="body_116" />
    <exclude name="body_116_body_117_stacked" body1="body_116" body2="body_117" />
    <exclude name="body_117_body_118_stacked" body1="body_117" body2="body_118" />
    <exclude name="body_118_body_119_stacked" body1="body_118" body2="body_119" />
    <exclude name="body_119_body_120_stacked" body1="body_119" body2="body_120" />
    <exclude name="body_120_body_121_stacked" body1="body_120" body2="body_121" />
    <exclude name="body_121_body_122_stacked" body1="body_121" body2="body_122" />
    <exclude name="body_122_body_123_stacked" body1="body_122" body2="body_123" />
    <exclude name="body_123_body_124_stacked" body1="body_123" body2="body_124" />
    <exclude name="body_124_body_125_stacked" body1="body_124" body2="body_125" />
    <exclude name="body_125_body_126_stacked" body1="body_125" body2="body_126" />
    <exclude name="body_126_body_127_stacked" body1="body_126" body2="body_127" />
    <exclude name="body_127_body_128_stacked" body1="body_127" body2="body_128" />
    <exclude name="body_128_body_129_stacked" body1="body_128" body2="body_129" />
    <exclude name="body_129_body_130_stacked" body1="body_129" body2="body_130" />
    <exclude name="body_130_body_131_stacked" body1="body_130" body2="body_131" />
    <exclude name="body_131_body_132_stacked" body1="body_131" body2="body_132" />
    <exclude name="body_132_body_133_stacked" body1="body_132" body2="body_133" />
    <exclude name="body_133_body_134_stacked" body1="body_133" body2="body_134" />
    <exclude name="body_134_body_135_stacked" body1="body_134" body2="body_135" />
    <exclude name="body_135_body_136_stacked" body1="body_135" body2="body_136" />
    <exclude name="body_136_body_137_stacked" body1="body_136" body2="body_137" />
    <exclude name="body_137_body_138_stacked" body1="body_137" body2="body_138" />
    <exclude name="body_138_body_139_stacked" body1="body_138" body2="body_139" />
    <exclude name="body_139_body_140_stacked" body1="body_139" body2="body_140" />
    <exclude name="body_140_body_141_stacked" body1="body_140" body2="body_141" />
    <exclude name="body_141_body_142_stacked" body1="body_141" body2="body_142" />
    <exclude name="body_142_body_143_stacked" body1="body_142" body2="body_143" />
    <exclude name="body_143_body_144_stacked" body1="body_143" body2="body_144" />
    <exclude name="body_144_body_145_stacked" body1="body_144" body2="body_145" />
    <exclude name="body_145_body_146_stacked" body1="body_145" body2="body_146" />
    <exclude name="body_146_body_147_stacked" body1="body_146" body2="body_147" />
    <exclude name="body_147_body_148_stacked" body1="body_147" body2="body_148" />
    <exclude name="body_148_body_149_stacked" body1="body_148" body2="body_149" />
    <exclude name="body_149_body_150_stacked" body1="body_149" body2="body_150" />
    <exclude name="body_150_body_151_stacked" body1="body_150" body2="body_151" />
    <exclude name="body_151_body_152_stacked" body1="body_151" body2="body_152" />
    <exclude name="body_152_body_153_stacked" body1="body_152" body2="body_153" />
    <exclude name="body_153_body_154_stacked" body1="body_153" body2="body_154" />
    <exclude name="body_154_body_155_stacked" body1="body_154" body2="body_155" />
    <exclude name="body_155_body_156_stacked" body1="body_155" body2="body_156" />
    <exclude name="body_156_body_157_stacked" body1="body_156" body2="body_157" />
    <exclude name="body_157_body_158_stacked" body1="body_157" body2="body_158" />
    <exclude name="body_158_body_159_stacked" body1="body_158" body2="body_159" />
    <exclude name="body_159_body_160_stacked" body1="body_159" body2="body_160" />
    <exclude name="body_160_body_161_stacked" body1="body_160" body2="body_161" />
    <exclude name="body_161_body_162_stacked" body1="body_161" body2="body_162" />
    <exclude name="body_162_body_163_stacked" body1="body_162" body2="body_163" />
    <exclude name="body_163_body_164_stacked" body1="body_163" body2="body_164" />
    <exclude name="body_164_body_165_stacked" body1="body_164" body2="body_165" />
    <exclude name="body_165_body_166_stacked" body1="body_165" body2="body_166" />
    <exclude name="body_166_body_167_stacked" body1="body_166" body2="body_167" />
    <exclude name="body_167_body_168_stacked" body1="body_167" body2="body_168" />
    <exclude name="body_168_body_169_stacked" body1="body_168" body2="body_169" />
    <exclude name="body_169_body_170_stacked" body1="body_169" body2="body_170" />
    <exclude name="body_170_body_171_stacked" body1="body_170" body2="body_171" />
    <exclude name="body_171_body_172_stacked" body1="body_171" body2="body_172" />
    <exclude name="body_172_body_173_stacked" body1="body_172" body2="body_173" />
    <exclude name="body_173_body_174_stacked" body1="body_173" body2="body_174" />
    <exclude name="body_174_body_175_stacked" body1="body_174" body2="body_175" />
    <exclude name="body_175_body_176_stacked" body1="body_175" body2="body_176" />
    <exclude name="body_176_body_177_stacked" body1="body_176" body2="body_177" />
    <exclude name="body_177_body_178_stacked" body1="body_177" body2="body_178" />
    <exclude name="body_178_body_179_stacked" body1="body_178" body2="body_179" />
    <exclude name="body_179_body_180_stacked" body1="body_179" body2="body_180" />
    <exclude name="body_180_body_181_stacked" body1="body_180" body2="body_181" />
    <exclude name="body_181_body_182_stacked" body1="body_181" body2="body_182" />
    <exclude name="body_182_body_183_stacked" body1="body_182" body2="body_183" />
    <exclude name="body_183_body_184_stacked" body1="body_183" body2="body_184" />
    <exclude name="body_184_body_185_stacked" body1="body_184" body2="body_185" />
    <exclude name="body_185_body_186_stacked" body1="body_185" body2="body_186" />
    <exclude name="body_186_body_187_stacked" body1="body_186" body2="body_187" />
    <exclude name="body_187_body_188_stacked" body1="body_187" body2="body_188" />
    <exclude name="body_188_body_189_stacked" body1="body_188" body2="body_189" />
    <exclude name="body_189_body_190_stacked" body1="body_189" body2="body_190" />
    <exclude name="body_190_body_191_stacked" body1="body_190" body2="body_191" />
    <exclude name="body_191_body_192_stacked" body1="body_191" body2="body_192" />
    <exclude name="body_192_body_193_stacked" body1="body_192" body2="body_193" />
    <exclude name="body_193_body_194_stacked" body1="body_193" body2="body_194" />
    <exclude name="body_194_body_195_stacked" body1="body_194" body2="body_195" />
    <exclude name="body_195_body_196_stacked" body1="body_195" body2="body_196" />
    <exclude name="body_196_body_197_stacked" body1="body_196" body2="body_197" />
    <exclude name="body_197_body_198_stacked" body1="body_197" body2="body_198" />
    <exclude name="body_198_body_199_stacked" body1="body_198" body2="body_199" />
    <exclude name="body_199_body_200_stacked" body1="body_199" body2="body_200" />
    <exclude name="body_200_body_201_stacked" body1="body_200" body2="body_201" />
    <exclude name="body_201_body_202_stacked" body1="body_201" body2="body_202" />
    <exclude name="body_202_body_203_stacked" body1="body_202" body2="body_203" />
    <exclude name="body_203_body_204_stacked" body1="body_203" body2="body_204" />
    <exclude name="body_204_body_205_stacked" body1="body_204" body2="body_205" />
    <exclude name="body_205_body_206_stacked" body1="body_205" body2="body_206" />
    <exclude name="body_206_body_207_stacked" body1="body_206" body2="body_207" />
    <exclude name="body_207_body_208_stacked" body1="body_207" body2="body_208" />
    <exclude name="body_208_body_209_stacked" body1="body_208" body2="body_209" />
    <exclude name="body_209_body_210_stacked" body1="body_209" body2="body_210" />
    <exclude name="body_210_body_211_stacked" body1="body_210" body2="body_211" />
    <exclude name="body_211_body_212_stacked" body1="body_211" body2="body_212" />
    <exclude name="body_212_body_213_stacked" body1="body_212" body2="body_213" />
    <exclude name="body_213_body_214_stacked" body1="body_213" body2="body_214" />
    <exclude name="body_214_body_215_stacked" body1="body_214" body2="body_215" />
    <exclude name="body_215_body_216_stacked" body1="body_215" body2="body_216" />
    <exclude name="body_216_body_217_stacked" body1="body_216" body2="body_217" />
    <exclude name="body_217_body_218_stacked" body1="body_217" body2="body_218" />
    <exclude name="body_218_body_219_stacked" body1="body_218" body2="body_219" />
    <exclude name="body_219_body_220_stacked" body1="body_219" body2="body_220" />
    <exclude name="body_220_body_221_stacked" body1="body_220" body2="body_221" />
    <exclude name="body_221_tail_stacked" body1="body_221" body2="tail" />
  </contact>
  <equality>
    <weld name="head_mocap_weld" site1="head_mocap_site" site2="head_front" />
    <connect name="head_body_001_link" site1="head_rear" site2="body_001_front" />
    <connect name="body_001_body_002_link" site1="body_001_rear" site2="body_002_front" />
    <connect name="body_002_body_003_link" site1="body_002_rear" site2="body_003_front" />
    <connect name="body_003_body_004_link" site1="body_003_rear" site2="body_004_front" />
    <connect name="body_004_body_005_link" site1="body_004_rear" site2="body_005_front" />
    <connect name="body_005_body_006_link" site1="body_005_rear" site2="body_006_front" />
    <connect name="body_006_body_007_link" site1="body_006_rear" site2="body_007_front" />
    <connect name="body_007_body_008_link" site1="body_007_rear" site2="body_008_front" />
    <connect name="body_008_body_009_link" site1="body_008_rear" site2="body_009_front" />
    <connect name="body_009_body_010_link" site1="body_009_rear" site2="body_010_front" />
    <connect name="body_010_body_011_link" site1="body_010_rear" site2="body_011_front" />
    <connect name="body_011_body_012_link" site1="body_011_rear" site2="body_012_front" />
    <connect name="body_012_body_013_link" site1="body_012_rear" site2="body_013_front" />
    <connect name="body_013_body_014_link" site1="body_013_rear" site2="body_014_front" />
    <connect name="body_014_body_015_link" site1="body_014_rear" site2="body_015_front" />
    <connect name="body_015_body_016_link" site1="body_015_rear" site2="body_016_front" />
    <connect name="body_016_body_017_link" site1="body_016_rear" site2="body_017_front" />
    <connect name="body_017_body_018_link" site1="body_017_rear" site2="body_018_front" />
    <connect name="body_018_body_019_link" site1="body_018_rear" site2="body_019_front" />
    <connect name="body_019_body_020_link" site1="body_019_rear" site2="body_020_front" />
    <connect name="body_020_body_021_link" site1="body_020_rear" site2="body_021_front" />
    <connect name="body_021_body_022_link" site1="body_021_rear" site2="body_022_front" />
    <connect name="body_022_body_023_link" site1="body_022_rear" site2="body_023_front" />
    <connect name="body_023_body_024_link" site1="body_023_rear" site2="body_024_front" />
    <connect name="body_024_body_025_link" site1="body_024_rear" site2="body_025_front" />
    <connect name="body_025_body_026_link" site1="body_025_rear" site2="body_026_front" />
    <connect name="body_026_body_027_link" site1="body_026_rear" site2="body_027_front" />
    <connect name="body_027_body_028_link" site1="body_027_rear" site2="body_028_front" />
    <connect name="body_028_body_029_link" site1="body_028_rear" site2="body_029_front" />
    <connect name="body_029_body_030_link" site1="body_029_rear" site2="body_030_front" />
    <connect name="body_030_body_031_link" site1="body_030_rear" site2="body_031_front" />
    <connect name="body_031_body_032_link" site1="body_031_rear" site2="body_032_front" />
    <connect name="body_032_body_033_link" site1="body_032_rear" site2="body_033_front" />
    <connect name="body_033_body_034_link" site1="body_033_rear" site2="body_034_front" />
    <connect name="body_034_body_035_link" site1="body_034_rear" site2="body_035_front" />
    <connect name="body_035_body_036_link" site1="body_035_rear" site2="body_036_front" />
    <connect name="body_036_body_037_link" site1="body_036_rear" site2="body_037_front" />
    <connect name="body_037_body_038_link" site1="body_037_rear" site2="body_038_front" />
    <connect name="body_038_body_039_link" site1="body_038_rear" site2="body_039_front" />
    <connect name="body_039_body_040_link" site1="body_039_rear" site2="body_040_front" />
    <connect name="body_040_body_041_link" site1="body_040_rear" site2="body_041_front" />
    <connect name="body_041_body_042_link" site1="body_041_rear" site2="body_042_front" />
    <connect name="body_042_body_043_link" site1="body_042_rear" site2="body_043_front" />
    <connect name="body_043_body_044_link" site1="body_043_rear" site2="body_044_front" />
    <connect name="body_044_body_045_link" site1="body_044_rear" site2="body_045_front" />
    <connect name="body_045_body_046_link" site1="body_045_rear" site2="body_046_front" />
    <connect name="body_046_body_047_link" site1="body_046_rear" site2="body_047_front" />
    <connect name="body_047_body_048_link" site1="body_047_rear" site2="body_048_front" />
    <connect name="body_048_body_049_link" site1="body_048_rear" site2="body_049_front" />
    <connect name="body_049_body_050_link" site1="body_049_rear" site2="body_050_front" />
    <connect name="body_050_body_051_link" site1="body_050_rear" site2="body_051_front" />
    <connect name="body_051_body_052_link" site1="body_051_rear" site2="body_052_front" />
    <connect name="body_052_body_053_link" site1="body_052_rear" site2="body_053_front" />
    <connect name="body_053_body_054_link" site1="body_053_rear" site2="body_054_front" />
    <connect name="body_054_body_055_link" site1="body_054_rear" site2="body_055_front" />
    <connect name="body_055_body_056_link" site1="body_055_rear" site2="body_056_front" />
    <connect name="body_056_body_057_link" site1="body_056_rear" site2="body_057_front" />
    <connect name="body_057_body_058_link" site1="body_057_rear" site2="body_058_front" />
    <connect name="body_058_body_059_link" site1="body_058_rear" site2="body_059_front" />
    <connect name="body_059_body_060_link" site1="body_059_rear" site2="body_060_front" />
    <connect name="body_060_body_061_link" site1="body_060_rear" site2="body_061_front" />
    <connect name="body_061_body_062_link" site1="body_061_rear" site2="body_062_front" />
    <connect name="body_062_body_063_link" site1="body_062_rear" site2="body_063_front" />
    <connect name="body_063_body_064_link" site1="body_063_rear" site2="body_064_front" />
    <connect name="body_064_body_065_link" site1="body_064_rear" site2="body_065_front" />
    <connect name="body_065_body_066_link" site1="body_065_rear" site2="body_066_front" />
    <connect name="body_066_body_067_link" site1="body_066_rear" site2="body_067_front" />
    <connect name="body_067_body_068_link" site1="body_067_rear" site2="body_068_front" />
    <connect name="body_068_body_069_link" site1="body_068_rear" site2="body_069_front" />
    <connect name="body_069_body_070_link" site1="body_069_rear" site2="body_070_front" />
    <connect name="body_070_body_071_link" site1="body_070_rear" site2="body_071_front" />
    <connect name="body_071_body_072_link" site1="body_071_rear" site2="body_072_front" />
    <connect name="body_072_body_073_link" site1="body_072_rear" site2="body_073_front" />
    <connect name="body_073_body_074_link" site1="body_073_rear" site2="body_074_front" />
    <connect name="body_074_body_075_link" site1="body_074_rear" site2="body_075_front" />
    <connect name="body_075_body_076_link" site1="body_075_rear" site2="body_076_front" />
    <connect name="body_076_body_077_link" site1="body_076_rear" site2="body_077_front" />
    <connect name="body_077_body_078_link" site1="body_077_rear" site2="body_078_front" />
    <connect name="body_078_body_079_link" site1="body_078_rear" site2="body_079_front" />
    <connect name="body_079_body_080_link" site1="body_079_rear" site2="body_080_front" />
    <connect name="body_080_body_081_link" site1="body_080_rear" site2="body_081_front" />
    <connect name="body_081_body_082_link" site1="body_081_rear" site2="body_082_front" />
    <connect name="body_082_body_083_link" site1="body_082_rear" site2="body_083_front" />
    <connect name="body_083_body_084_link" site1="body_083_rear" site2="body_084_front" />
    <connect name="body_084_body_085_link" site1="body_084_rear" site2="body_085_front" />
    <connect name="body_085_body_086_link" site1="body_085_rear" site2="body_086_front" />
    <connect name="body_086_body_087_link" site1="body_086_rear" site2="body_087_front" />
    <connect name="body_087_body_088_link" site1="body_087_rear" site2="body_088_front" />
    <connect name="body_088_body_089_link" site1="body_088_rear" site2="body_089_front" />
    <connect name="body_089_body_090_link" site1="body_089_rear" site2="body_090_front" />
    <connect name="body_090_body_091_link" site1="body_090_rear" site2="body_091_front" />
    <connect name="body_091_body_092_link" site1="body_091_rear" site2="body_092_front" />
    <connect name="body_092_body_093_link" site1="body_092_rear" site2="body_093_front" />
    <connect name="body_093_body_094_link" site1="body_093_rear" site2="body_094_front" />
    <connect name="body_094_body_095_link" site1="body_094_rear" site2="body_095_front" />
    <connect name="body_095_body_096_link" site1="body_095_rear" site2="body_096_front" />
    <connect name="body_096_body_097_link" site1="body_096_rear" site2="body_097_front" />
    <connect name="body_097_body_098_link" site1="body_097_rear" site2="body_098_front" />
    <connect name="body_098_body_099_link" site1="body_098_rear" site2="body_099_front" />
    <connect name="body_099_body_100_link" site1="body_099_rear" site2="body_100_front" />
    <connect name="body_100_body_101_link" site1="body_100_rear" site2="body_101_front" />
    <connect name="body_101_body_102_link" site1="body_101_rear" site2="body_102_front" />
    <connect name="body_102_body_103_link" site1="body_102_rear" site2="body_103_front" />
    <connect name="body_103_body_104_link" site1="body_103_rear" site2="body_104_front" />
    <connect name="body_104_body_105_link" site1="body_104_rear" site2="body_105_front" />
    <connect name="body_105_body_106_link" site1="body_105_rear" site2="body_106_front" />
    <connect name="body_106_body_107_link" site1="body_106_rear" site2="body_107_front" />
    <connect name="body_107_body_108_link" site1="body_107_rear" site2="body_108_front" />
    <connect name="body_108_body_109_link" site1="body_108_rear" site2="body_109_front" />
    <connect name="body_109_body_110_link" site1="body_109_rear" site2="body_110_front" />
    <connect name="body_110_body_111_link" site1="body_110_rear" site2="body_111_front" />
    <connect name="body_111_body_112_link" site1="body_111_rear" site2="body_112_front" />
    <connect name="body_112_body_113_link" site1="body_112_rear" site2="body_113_front" />
    <connect name="body_113_body_114_link" site1="body_113_rear" site2="body_114_front" />
    <connect name="body_114_body_115_link" site1="body_114_rear" site2="body_115_front" />
    <connect name="body_115_body_116_link" site1="body_115_rear" site2="body_116_front" />
    <connect name="body_116_body_117_link" site1="body_116_rear" site2="body_117_front" />
    <connect name="body_117_body_118_link" site1="body_117_rear" site2="body_118_front" />
    <connect name="body_118_body_119_link" site1="body_118_rear" site2="body_119_front" />
    <connect name="body_119_body_120_link" site1="body_119_rear" site2="body_120_front" />
    <connect name="body_120_body_121_link" site1="body_120_rear" site2="body_121_front" />
    <connect name="body_121_body_122_link" site1="body_121_rear" site2="body_122_front" />
    <connect name="body_122_body_123_link" site1="body_122_rear" site2="body_123_front" />
    <connect name="body_123_body_124_link" site1="body_123_rear" site2="body_124_front" />
    <connect name="body_124_body_125_link" site1="body_124_rear" site2="body_125_front" />
    <connect name="body_125_body_126_link" site1="body_125_rear" site2="body_126_front" />
    <connect name="body_126_body_127_link" site1="body_126_rear" site2="body_127_front" />
    <connect name="body_127_body_128_link" site1="body_127_rear" site2="body_128_front" />
    <connect name="body_128_body_129_link" site1="body_128_rear" site2="body_129_front" />
    <connect name="body_129_body_130_link" site1="body_129_rear" site2="body_130_front" />
    <connect name="body_130_body_131_link" site1="body_130_rear" site2="body_131_front" />
    <connect name="body_131_body_132_link" site1="body_131_rear" site2="body_132_front" />
    <connect name="body_132_body_133_link" site1="body_132_rear" site2="body_133_front" />
    <connect name="body_133_body_134_link" site1="body_133_rear" site2="body_134_front" />
    <connect name="body_134_body_135_link" site1="body_134_rear" site2="body_135_front" />
    <connect name="body_135_body_136_link" site1="body_135_rear" site2="body_136_front" />
    <connect name="body_136_body_137_link" site1="body_136_rear" site2="body_137_front" />
    <connect name="body_137_body_138_link" site1="body_137_rear" site2="body_138_front" />
    <connect name="body_138_body_139_link" site1="body_138_rear" site2="body_139_front" />
    <connect name="body_139_body_140_link" site1="body_139_rear" site2="body_140_front" />
    <connect name="body_140_body_141_link" site1="body_140_rear" site2="body_141_front" />
    <connect name="body_141_body_142_link" site1="body_141_rear" site2="body_142_front" />
    <connect name="body_142_body_143_link" site1="body_142_rear" site2="body_143_front" />
    <connect name="body_143_body_144_link" site1="body_143_rear" site2="body_144_front" />
    <connect name="body_144_body_145_link" site1="body_144_rear" site2="body_145_front" />
    <connect name="body_145_body_146_link" site1="body_145_rear" site2="body_146_front" />
    <connect name="body_146_body_147_link" site1="body_146_rear" site2="body_147_front" />
    <connect name="body_147_body_148_link" site1="body_147_rear" site2="body_148_front" />
    <connect name="body_148_body_149_link" site1="body_148_rear" site2="body_149_front" />
    <connect name="body_149_body_150_link" site1="body_149_rear" site2="body_150_front" />
    <connect name="body_150_body_151_link" site1="body_150_rear" site2="body_151_front" />
    <connect name="body_151_body_152_link" site1="body_151_rear" site2="body_152_front" />
    <connect name="body_152_body_153_link" site1="body_152_rear" site2="body_153_front" />
    <connect name="body_153_body_154_link" site1="body_153_rear" site2="body_154_front" />
    <connect name="body_154_body_155_link" site1="body_154_rear" site2="body_155_front" />
    <connect name="body_155_body_156_link" site1="body_155_rear" site2="body_156_front" />
    <connect name="body_156_body_157_link" site1="body_156_rear" site2="body_157_front" />
    <connect name="body_157_body_158_link" site1="body_157_rear" site2="body_158_front" />
    <connect name="body_158_body_159_link" site1="body_158_rear" site2="body_159_front" />
    <connect name="body_159_body_160_link" site1="body_159_rear" site2="body_160_front" />
    <connect name="body_160_body_161_link" site1="body_160_rear" site2="body_161_front" />
    <connect name="body_161_body_162_link" site1="body_161_rear" site2="body_162_front" />
    <connect name="body_162_body_163_link" site1="body_162_rear" site2="body_163_front" />
    <connect name="body_163_body_164_link" site1="body_163_rear" site2="body_164_front" />
    <connect name="body_164_body_165_link" site1="body_164_rear" site2="body_165_front" />
    <connect name="body_165_body_166_link" site1="body_165_rear" site2="body_166_front" />
    <connect name="body_166_body_167_link" site1="body_166_rear" site2="body_167_front" />
    <connect name="body_167_body_168_link" site1="body_167_rear" site2="body_168_front" />
    <connect name="body_168_body_169_link" site1="body_168_rear" site2="body_169_front" />
    <connect name="body_169_body_170_link" site1="body_169_rear" site2="body_170_front" />
    <connect name="body_170_body_171_link" site1="body_170_rear" site2="body_171_front" />
    <connect name="body_171_body_172_link" site1="body_171_rear" site2="body_172_front" />
    <connect name="body_172_body_173_link" site1="body_172_rear" site2="body_173_front" />
    <connect name="body_173_body_174_link" site1="body_173_rear" site2="body_174_front" />
    <connect name="body_174_body_175_link" site1="body_174_rear" site2="body_175_front" />
    <connect name="body_175_body_176_link" site1="body_175_rear" site2="body_176_front" />
    <connect name="body_176_body_177_link" site1="body_176_rear" site2="body_177_front" />
    <connect name="body_177_body_178_link" site1="body_177_rear" site2="body_178_front" />
    <connect name="body_178_body_179_link" site1="body_178_rear" site2="body_179_front" />
    <connect name="body_179_body_180_link" site1="body_179_rear" site2="body_180_front" />
    <connect name="body_180_body_181_link" site1="body_180_rear" site2="body_181_front" />
    <connect name="body_181_body_182_link" site1="body_181_rear" site2="body_182_front" />
    <connect name="body_182_body_183_link" site1="body_182_rear" site2="body_183_front" />
    <connect name="body_183_body_184_link" site1="body_183_rear" site2="body_184_front" />
    <connect name="body_184_body_185_link" site1="body_184_rear" site2="body_185_front" />
    <connect name="body_185_body_186_link" site1="body_185_rear" site2="body_186_front" />
    <connect name="body_186_body_187_link" site1="body_186_rear" site2="body_187_front" />
    <connect name="body_187_body_188_link" site1="body_187_rear" site2="body_188_front" />
    <connect name="body_188_body_189_link" site1="body_188_rear" site2="body_189_front" />
    <connect name="body_189_body_190_link" site1="body_189_rear" site2="body_190_front" />
    <connect name="body_190_body_191_link" site1="body_190_rear" site2="body_191_front" />
    <connect name="body_191_body_192_link" site1="body_191_rear" site2="body_192_front" />
    <connect name="body_192_body_193_link" site1="body_192_rear" site2="body_193_front" />
    <connect name="body_193_body_194_link" site1="body_193_rear" site2="body_194_front" />
    <connect name="body_194_body_195_link" site1="body_194_rear" site2="body_195_front" />
    <connect name="body_195_body_196_link" site1="body_195_rear" site2="body_196_front" />
    <connect name="body_196_body_197_link" site1="body_196_rear" site2="body_197_front" />
    <connect name="body_197_body_198_link" site1="body_197_rear" site2="body_198_front" />
    <connect name="body_198_body_199_link" site1="body_198_rear" site2="body_199_front" />
    <connect name="body_199_body_200_link" site1="body_199_rear" site2="body_200_front" />
    <connect name="body_200_body_201_link" site1="body_200_rear" site2="body_201_front" />
    <connect name="body_201_body_202_link" site1="body_201_rear" site2="body_202_front" />
    <connect name="body_202_body_203_link" site1="body_202_rear" site2="body_203_front" />
    <connect name="body_203_body_204_link" site1="body_203_rear" site2="body_204_front" />
    <connect name="body_204_body_205_link" site1="body_204_rear" site2="body_205_front" />
    <connect name="body_205_body_206_link" site1="body_205_rear" site2="body_206_front" />
    <connect name="body_206_body_207_link" site1="body_206_rear" site2="body_207_front" />
    <connect name="body_207_body_208_link" site1="body_207_rear" site2="body_208_front" />
    <connect name="body_208_body_209_link" site1="body_208_rear" site2="body_209_front" />
    <connect name="body_209_body_210_link" site1="body_209_rear" site2="body_210_front" />
    <connect name="body_210_body_211_link" site1="body_210_rear" site2="body_211_front" />
    <connect name="body_211_body_212_link" site1="body_211_rear" site2="body_212_front" />
    <connect name="body_212_body_213_link" site1="body_212_rear" site2="body_213_front" />
    <connect name="body_213_body_214_link" site1="body_213_rear" site2="body_214_front" />
    <connect name="body_214_body_215_link" site1="body_214_rear" site2="body_215_front" />
    <connect name="body_215_body_216_link" site1="body_215_rear" site2="body_216_front" />
    <connect name="body_216_body_217_link" site1="body_216_rear" site2="body_217_front" />
    <connect name="body_217_body_218_link" site1="body_217_rear" site2="body_218_front" />
    <connect name="body_218_body_219_link" site1="body_218_rear" site2="body_219_front" />
    <connect name="body_219_body_220_link" site1="body_219_rear" site2="body_220_front" />
    <connect name="body_220_body_221_link" site1="body_220_rear" site2="body_221_front" />
    <connect name="body_221_tail_link" site1="body_221_rear" site2="tail_front" />
  </equality>
</mujoco>
