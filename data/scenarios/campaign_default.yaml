# The training campaign of the default ROM (data/rom/default.h5, data/README.md): full-order
# two-way runs around the reference scenario on the medium grid (0.1 m cells along the cars'
# paths, 1 ms exchange step), 19 runs:
#   - crosswind 6 / 10 / 14 m/s x lateral gap 0.75 / 1.25 / 1.75 m (car 1's apparent yaw angle
#     16.7 / 26.6 / 35.0 deg at 20 m/s);
#   - the crosswind from the other side (toward -y, the reference study's warning: it closes the gap;
#     these runs end when the cars touch, time.end_at_contact, since there is no contact model);
#   - another speed pair (25 and 35 m/s);
#   - two forced-motion runs (prescribed sway and yaw about the straight paths), from which the ROM
#     learns how the cars' own motion changes their forces;
#   - five uncoupled runs (straight paths, the grid's corners and centre): in a two-way run the gap
#     grows with X/L as the cars drift (by 2-3 m at X/L = 1.5), so gap and position change together
#     and the map cannot tell their effects apart; at a fixed gap it can (docs/rom.md).
#     Like the forced runs they teach the map only.
# Held out for verification, fixed before training (data/scenarios/verify_heldout.yaml): the
# reference scenario itself (10 m/s, 1.0 m), 8 m/s at 1.5 m, 12 m/s at 1.0 m; and 17 m/s, outside
# the envelope.
#   overtake campaign data/scenarios/campaign_default.yaml --out DIR      (resumable: re-run it)
#   overtake train DIR/manifest.txt --out data/rom/default.h5 --skip-start 1.5
#
# The plan view relaxed toward the freestream (cfd.plan_view_relaxation_rate: 5, docs/cfd.md "The
# plan-view relaxation"): without it the 2D wake is chaotic (replicas 1 mm apart differ by
# 9-108 % of the loads' peak-to-peak), and a campaign would have to run every scenario several
# times (replicas: N) and fit their mean; with it a 1 mm replica agrees to below 0.05 %, and each
# scenario runs once: 19 runs, 4-8 minutes each on one core, about an hour two at a time, resumable.
kind: campaign
name: default
replicas: 1
base: paper_overtaking.yaml
parallel: 1
set:
  cfd.grid: medium
  cfd.plan_view_relaxation_rate: 5
  output.snapshot_every_steps: 10
grid:
  wind.speed: [6.0, 10.0, 14.0]
  cars[1].gap: [0.75, 1.25, 1.75]
runs:
  - name: opposite_w10_gap1.25
    set:
      wind.speed: 10.0
      wind.blows_toward_deg: -90
      cars[1].gap: 1.25
      time.end_at_contact: true
  - name: opposite_w6_gap1.25
    set:
      wind.speed: 6.0
      wind.blows_toward_deg: -90
      cars[1].gap: 1.25
      time.end_at_contact: true
  - name: speeds25-35_w10_gap1.25
    set:
      cars[0].speed: 25.0
      cars[1].speed: 35.0
      wind.speed: 10.0
      cars[1].gap: 1.25
  - name: forced_sway_w10_gap1.25
    set:
      coupling: forced
      wind.speed: 10.0
      cars[1].gap: 1.25
      cars[0].forced: {sway_amplitude: 0.10, sway_frequency: 0.8, yaw_amplitude_deg: 1.0, yaw_frequency: 0.8}
      cars[1].forced: {sway_amplitude: 0.10, sway_frequency: 1.1, yaw_amplitude_deg: 1.0, yaw_frequency: 1.1, phase_deg: 90}
  - name: forced_yaw_w14_gap0.75
    set:
      coupling: forced
      wind.speed: 14.0
      cars[1].gap: 0.75
      cars[0].forced: {sway_amplitude: 0.05, sway_frequency: 1.5, yaw_amplitude_deg: 1.5, yaw_frequency: 0.6, phase_deg: 45}
      cars[1].forced: {sway_amplitude: 0.05, sway_frequency: 0.7, yaw_amplitude_deg: 1.5, yaw_frequency: 1.4}
  - name: uncoupled_w6_gap0.75
    set:
      coupling: uncoupled
      wind.speed: 6.0
      cars[1].gap: 0.75
  - name: uncoupled_w6_gap1.75
    set:
      coupling: uncoupled
      wind.speed: 6.0
      cars[1].gap: 1.75
  - name: uncoupled_w10_gap1.25
    set:
      coupling: uncoupled
      wind.speed: 10.0
      cars[1].gap: 1.25
  - name: uncoupled_w14_gap0.75
    set:
      coupling: uncoupled
      wind.speed: 14.0
      cars[1].gap: 0.75
  - name: uncoupled_w14_gap1.75
    set:
      coupling: uncoupled
      wind.speed: 14.0
      cars[1].gap: 1.75
