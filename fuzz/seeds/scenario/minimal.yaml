name: minimal
forecast: {path: model/*.nc, layout: roms, variables: {u: u_sur}}
area: {lon_min: -9.0, lon_max: -8.7, lat_min: 38.40, lat_max: 38.55, resolution_m: 100}
vehicle: {speed_mps: 1.2, min_depth_m: 2}
target: {lon: -8.80, lat: 38.46, radius_m: 100}
window: {start: 2018-09-13T23:30Z, duration: 12h, departure_step: 10min, arrival_margin: 1h}
solver: {preset: fast, threads: 2, max_memory_gib: 4}
run: {stage_timeout: 30min}
