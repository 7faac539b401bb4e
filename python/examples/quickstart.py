"""The README's example: the TBM 850 study from Python, and one optimum blade."""

import proptrade

study = proptrade.Mission.from_toml("missions/tbm850-loiter-dash.toml").run()
print(study.text())                      # the answer, as `proptrade mission` prints it
print(study.verdict["shaft_energy_saving_percent"], "% shaft energy saved")
print(study.designs)                     # every table of `mission --out` is a DataFrame

prop = proptrade.Propeller.from_toml("missions/props/tbm850.toml")
best = prop.optimize(speed="300 kt", rpm=2000, power="850 hp")
print(best.ct, best.efficiency)
print(best.stations.select("x", "beta_deg", "cl"))
