# Designer library (formation_ui) — see issue 3.
