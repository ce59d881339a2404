# clumped_mill resolved configuration
# Every key with its resolved value; comment: unit, allowed values, meaning.
ribbon:
  formula: "B"  # -; one of: A | B; ribbon formula; sets ribbon.density to Table 2's value (A 4000, B 7000 kg/m^3)
  sphere_radius: 0.0009  # m; [1e-05, 0.05]; radius of the ribbon's spheres
  length: 0.1008  # m; [1e-04, 1]; ribbon length; spheres along it = round(length / sphere diameter)
  width: 0.0252  # m; [1e-04, 1]; ribbon width; spheres across it = round(width / sphere diameter)
  density: 7000  # kg/m^3; [100, 30000]; ribbon density
mill:
  bar_radius: 0.01  # m; [0.001, 0.1]; bar radius (20 mm bars)
  bar_centre_radius: 0.175  # m; [0.02, 2]; radius of the bar centres about the mill axis
  bar_trough_gap: 0  # m; [0, 0.05]; clearance between bar and trough (0 clumped mill, 1 mm bonded mill)
  length_to_diameter: 1.89  # -; [0.2, 10]; trough length over trough diameter
  bar_count: 4  # -; [1, 12]; number of bars
  speed_rpm: 65  # rpm; [1, 300]; rotor speed
  direction: 1  # -; [-1, 1]; +1 counter-clockwise seen from +x (bar rises at +y), -1 clockwise
  initial_phase_deg: 45  # deg; [-360, 360]; angle of bar 0 from +y towards +z at t = 0
  trough_facets: 360  # -; [16, 4096]; flat facets approximating the half-cylinder trough
feeder:
  ribbon_count: 8  # -; [1, 100000]; ribbons fed
  interval: 1  # s; [0.05, 100]; time between releases
  initial_speed: 2.5  # m/s; [0, 20]; downward speed at release
  clearance: 0.001  # m; [0, 1]; height of a new ribbon's lowest point above the top of the mill
  position: "centre"  # -; one of: centre | spread; over the mill axis, or uniformly spread across the opening
  orientation: "width_across_axis"  # -; one of: width_along_axis | width_across_axis | random_yaw; which way the ribbon's width points (its long side is vertical)
  random_phase: true  # -; true | false; delay each release by a uniform random fraction of one bar-pass interval
  first_release: 0  # s; [0, 10000]; time of the first release
contact:
  ribbon_ribbon:
    restitution: 0.3  # -; [0, 1]; ribbon-ribbon: normal coefficient of restitution
    sliding_friction: 0.5  # -; [0, 10]; ribbon-ribbon: Coulomb sliding friction coefficient
    rolling_friction: 0.01  # -; [0, 1]; ribbon-ribbon: rolling friction coefficient (torque = mu_r R F_n)
  ribbon_steel:
    restitution: 0.4  # -; [0, 1]; ribbon-steel: normal coefficient of restitution
    sliding_friction: 0.5  # -; [0, 10]; ribbon-steel: Coulomb sliding friction coefficient
    rolling_friction: 0.01  # -; [0, 1]; ribbon-steel: rolling friction coefficient (torque = mu_r R F_n)
solver:
  time_step: 1e-04  # s; [1e-07, 0.001]; fixed time step
  iterations: 10  # -; [1, 1000]; sequential-impulse iterations
run:
  mode: "first_impact"  # -; one of: kept | first_impact; keep ribbons in the mill after their first impact, or remove each at it
  follow_time: 2  # s; [0.01, 100]; a ribbon with no contact this long after release is recorded as a miss
  escape_margin: 0.05  # m; [0.001, 10]; a body this far outside the mill has escaped and the run is unstable
  seed: 1  # -; [0, 2^64); seed of the release schedule (phase, heading, position)
render:
  enabled: false  # -; true | false; write PNG frames to frames/<view>/ (and MP4s)
  interval: 0.02  # s; [1e-05, 10000]; simulated time between frames
  width: 800  # px; [64, 8192]; frame width
  height: 600  # px; [64, 8192]; frame height
  views:
    end: true  # -; true | false; end view along the mill axis (paper Figs 4, 7)
    side: false  # -; true | false; side view from -y
    oblique: false  # -; true | false; oblique 3D view
  colour: "ribbon"  # -; one of: ribbon | speed; colour spheres by ribbon/fragment id or by speed (with a colour bar)
  speed_max: 5  # m/s; [0.001, 1000]; speed at the top of the colour bar
  video: true  # -; true | false; also write frames/<view>.mp4 when an encoder is available
  fps: 25  # 1/s; [1, 240]; frames per second of the MP4
  plots: false  # -; true | false; run the scene's plot script on its outputs at the end
vtk:
  enabled: false  # -; true | false; write VTK PolyData (vtk/*.vtp) and .pvd time series
  interval: 0.05  # s; [1e-05, 10000]; simulated time between VTK outputs
