"""The README's "Design your own": pins for your cylinder and target ranges, the figures of that design with
its targets, a tolerance study, which dimension matters, the design file and the workspace exported."""

import asmkin
from asmkin import design, design_file, plotting

cylinder = asmkin.CylinderSpec(0.20, 0.08)  # 0.20 m retracted, 0.08 m stroke
syn = design.synthesize(cylinder, steer=0.45, rear_pitch=(-0.25, 0.30), front_pitch=(-0.50, 0.55))  # ~3 s
print(syn.table())  # achieved ranges [rad], errors, limiting cylinders, moment arms
m = syn.mechanism
design_file.to_json(m, "mine.json")  # then: asmkin reproduce --design mine.json --out results
plotting.save_figures("figures", m, targets=syn)  # Figs. 8-11 and drawings, your targets, no paper values
mc = design.monte_carlo_ranges(m, 0.0001, samples=20000, seed=1)  # every pin ±0.1 mm, uniform
mc.plot(targets=syn).savefig("tolerances.png")  # histograms of the range ends
c = mc.contributions()  # each pin's share of the variance of each range end and width
print(c.table())
c.plot().savefig("contributions.png")  # the tornado chart
print([x.dimension for x in c.ranking("front_pitch", "width")[:2]])  # which pins to hold tight
m.workspace(n_steer=21, n_rear=11, n_front=11).to_ply("workspace.ply")  # ParaView, MeshLab
