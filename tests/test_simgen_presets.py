"""The presets of simgen run: `paper` pinned (every figure of the 145-junction data was made with it), and
`multinode` (the multi-node dataset from version 4) as `paper` with the changes it names."""

from __future__ import annotations

import json

from simgen.config import MULTINODE_TURN_ALIGNMENT_SHARE, PRESETS, config_from_dict

PAPER = {
    "preset": "paper", "seed": 0, "step_length_s": 0.04,
    "trajectories_train": 5800, "trajectories_val": 2000, "trajectories_test": 2000,
    "min_per_intersection": 8, "max_intersections": 0, "sim_time_cap_s": 900.0, "stall_s": 300.0,
    "pre_entry_s": 5.0, "pre_entry_m": 60.0, "max_pre_entry_s": 20.0, "max_junction_standing_s": 60.0,
    "approach_m": 100.0, "include_uturns": True,
    "traffic": {
        "flow_per_movement_vph_min": 60.0, "flow_per_movement_vph_max": 700.0, "demand_window_s": 60.0,
        "depart_speed_frac_min": 0.3, "depart_speed_frac_max": 1.0, "speed_factor_mean": 1.0,
        "speed_factor_std": 0.1, "sigma_min": 0.0, "sigma_max": 0.7, "tau_s_min": 0.6, "tau_s_max": 1.4,
        "lateral_resolution_m": 0.8, "max_speed_lat_mps_min": 0.5, "max_speed_lat_mps_max": 1.5,
        "turn_alignment_share": 0.0, "turn_alignment_m_min": 10.0, "turn_alignment_m_max": 50.0,
        "lateral_offset_share": 0.0, "lateral_offset_m_mean": 0.15, "lateral_offset_m_std": 0.3,
        "lane_change_share": 0.25, "exit_margin_m": 8.0},
    "noise": {"enabled": False, "position_std_m": 0.15, "heading_std_rad": 0.02, "drop_prob": 0.02},
}


def test_the_paper_preset_is_the_one_every_figure_was_made_with():
    assert PRESETS["paper"].to_dict() == PAPER


def test_the_multinode_preset_is_paper_with_the_multinode_totals_and_turn_alignment():
    mn = PRESETS["multinode"].to_dict()
    expected = json.loads(json.dumps(PAPER))
    expected.update(preset="multinode", trajectories_train=1824, trajectories_val=708, trajectories_test=708)
    expected["traffic"]["turn_alignment_share"] = MULTINODE_TURN_ALIGNMENT_SHARE
    assert mn == expected and 0.0 < MULTINODE_TURN_ALIGNMENT_SHARE <= 1.0
    # the manifest holds this dict: the version is read back from it
    assert config_from_dict(json.loads(json.dumps(mn))) == PRESETS["multinode"]
