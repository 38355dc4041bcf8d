"""What the paper states, as data: numbers from its text (and, marked so, from the labels of
its figures as the text extraction of the PDF carries them), and its trend statements and
conclusions, each with how it is checked on our runs. These numbers are expectations to
compare with, never inputs of the model."""
from __future__ import annotations

#: (figure, quantity, paper's value, where it is stated, our-summary getter name)
NUMBERS = [
    ("fig9", "time of the peak temperature", "24 ms", "section 3.2 text", "t_peak"),
    ("fig9", "peak temperature", "~63.6 degC (rise ~23.6 K)", "largest Fig. 9(c)/(d) colour-bar label", "T_peak"),
    ("fig9", "lift-off time (full film)", "73 ms", "section 3.2 text", "t_lift"),
    ("fig9", "lift-off speed", "730 rpm", "section 3.2 text", "rpm_lift"),
    ("fig9", "min. film thickness at the initial stage", "< 0.5 um", "section 3.2 text", "h_early"),
    ("fig10", "max. contact pressure at 1 / 12 / 24 / 36 / 48 / 70 ms",
     "35.2 / 33.8 / 30.4 / 20.5 / 8.86 / 0.08 MPa", "Fig. 10(a) colour-bar labels", "pc_times"),
    ("fig11", "peak thermal expansion (at 24 ms)", "1.5 um", "section 3.2 text", "exp_peak"),
    ("fig12", "max. fluid pressure at lift-off, all three acceleration times", "~30 MPa",
     "section 3.3 text", "p_lift_ta"),
    ("fig16", "min. effective clearance at F = 1400 N, C = 10 um", "4.21 um", "section 3.4 text", "ceff_1400_10"),
    ("fig5", "max. temperature, Proelss case A / B", "75.1 / 83.0 degC",
     "Fig. 5(a) colour-bar maxima of the present results", "T_prolss"),
    ("fig6", "max. temperature, Kucinschi et al. at 30 s / 600 s", "36.0 / 42.8 degC",
     "Fig. 6 colour-bar maxima", "T_kucinschi"),
    ("fig7", "contact time of the Mokhtar et al. start-up (0 -> 850 rpm in 0.3 s)",
     "in Fig. 7(b) only, no value in the text", "section 3.1.2", "t_contact_mokhtar"),
]

#: Trend statements and conclusions: (id, figure(s), paper's statement, checker name).
STATEMENTS = [
    ("3.2-a", "fig8", "The dynamic contact load is underestimated when the thermal effect is absent "
     "(thermal model: larger contact load).", "thermal_more_contact"),
    ("3.2-b", "fig8", "The eccentricity ratio of the thermal model is less than that of the isothermal model.",
     "thermal_less_eccentric"),
    ("3.2-c", "fig9", "The maximum temperature rises rapidly at first (to 24 ms), then decreases until lift-off.",
     "temperature_rises_then_falls"),
    ("3.2-d", "fig9", "The minimum film thickness is below 0.5 um at the initial stage.", "thin_film_early"),
    ("3.2-e", "fig9", "At 1 and 6 ms the temperature is concentrated at the bottom of the shell; it becomes "
     "more uniform towards lift-off.", "hot_spot_at_bottom"),
    ("3.2-f", "fig10", "The contact area decreases continuously during start-up.", "contact_area_shrinks"),
    ("3.2-g", "fig10", "The contact region moves in the direction of rotation.", "contact_moves_with_rotation"),
    ("3.2-h", "fig10", "After 48 ms the contact concentrates on both sides (bearing edges).", "edge_contact_48ms"),
    ("3.2-i", "fig11", "The thermal expansion grows to its maximum at 24 ms and decreases afterwards.",
     "expansion_peaks_early"),
    ("3.2-j", "fig11", "The growing fluid pressure reduces the contact pressure.", "fluid_up_contact_down"),
    ("3.3-a", "fig12", "A shorter acceleration time gives a larger maximum temperature and thermal expansion.",
     "short_ta_hotter"),
    ("3.3-b", "fig12", "A shorter acceleration time gives a smaller lift-off time and a larger lift-off speed.",
     "short_ta_lift"),
    ("3.3-c", "fig12", "A shorter acceleration time gives a smaller contact load before lift-off.",
     "short_ta_less_contact"),
    ("3.3-d", "fig12", "A shorter acceleration time gives a smaller eccentricity ratio.", "short_ta_less_eccentric"),
    ("3.3-e", "fig12", "The maximum fluid pressure at lift-off is about the same (~30 MPa) for the three times.",
     "same_lift_pressure"),
    ("3.3-f", "fig13", "A smaller maximum temperature at a larger acceleration time and a larger clearance; "
     "the clearance has a limited effect.", "map_temperature"),
    ("3.3-g", "fig13", "A larger lift-off speed at a shorter acceleration time and a larger clearance.",
     "map_lift_speed"),
    ("3.4-a", "fig14", "The maximum temperature and thermal expansion decrease with increasing clearance.",
     "clearance_cooler"),
    ("3.4-b", "fig14", "A small clearance yields a low maximum fluid and contact pressure.",
     "small_clearance_low_pressure"),
    ("3.4-c", "fig14", "A shorter lift-off time at a smaller clearance.", "small_clearance_early_lift"),
    ("3.4-d", "fig14", "The clearance affects the contact load and friction coefficient only slightly.",
     "clearance_slight_contact"),
    ("3.4-e", "fig14", "Increasing the clearance reduces the minimum film thickness.", "clearance_thinner_film"),
    ("3.4-f", "fig16", "The effective clearance decreases with increasing load (larger load, higher temperature).",
     "load_less_clearance"),
    ("3.4-g", "fig16", "The maximum contact and fluid pressure are sensitive to the clearance.",
     "pressure_sensitive_to_clearance"),
    ("3.5-a", "fig17", "A thinner shell gives a larger maximum temperature and thermal expansion.", "thin_shell_hotter"),
    ("3.5-b", "fig18", "A thinner shell gives a larger loss of clearance.", "thin_shell_less_clearance"),
    ("3.5-c", "fig18", "A thinner shell gives a larger contact and fluid pressure.", "thin_shell_more_pressure"),
    ("4-(1)", "fig9", "Conclusion 1: the maximum temperature occurs before the journal is completely separated "
     "from the bearing.", "peak_before_lift"),
    ("4-(2)", "fig12", "Conclusion 2: a shorter acceleration time reduces the asperity contact but increases the "
     "maximum temperature and thermal expansion; a smaller lift-off speed at a larger start-up time.",
     "conclusion2"),
    ("4-(3)", "fig16", "Conclusion 3: decreasing the clearance significantly reduces the maximum contact pressure "
     "and slightly increases the maximum temperature and thermal expansion; a small clearance is prone to "
     "seizure, especially at heavy load.", "conclusion3"),
    ("4-(4)", "fig18", "Conclusion 4: a thinner shell gives a higher maximum temperature, a smaller effective "
     "clearance and a larger contact pressure at the initial stage.", "conclusion4"),
]
