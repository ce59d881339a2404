# -*- coding: utf-8 -*-
# The three-point bend test of a single-layer bonded-sphere ribbon (formula A or B) in Yade
# 2023.02a (Debian's `yade`): the independent reference ribbonmill's bend test is held against
# (notes/bonds-and-bend-test.md, "Support friction"). Writes into out/ under the folder it is
# run from.
#
#   yade -n -x -j1 tools/yade/bend_test_yade.py key=value ...
#   keys: formula=A|B (defaults below), vblade (m/s), mu (ribbon-support/blade friction), tag,
#         span (mm), R (mm), nl, nw, rho, E (Pa), sig (Pa, tensile = shear), dt (s),
#         dzmax (mm), chk (bond-check period before the first break, steps), post (steps after
#         first break before stopping)
#   formula A: R 0.9 mm, 28 x 11, rho 4000, E 60 MPa, sig 2.9 MPa, dt 2e-6
#   formula B: R 0.45 mm, 56 x 29, rho 7000, E 300 MPa, sig 4.5 MPa,
#              dt = 2e-6 * (R/0.9mm) * sqrt((rho/E)/(4000/60e6))  (same safety factor as A)
#
# Ribbon: 11 (y, width) x 28 (x, length) touching spheres, d = 1.8 mm, square packing, one layer
# (centres at z = 0). Bonds between horizontal (x and y) neighbours only, none diagonal.
#
# Bond model (parallel-bond / beam, defined here so other codes can reproduce it exactly):
#   L = 2R (centre distance), A = pi Rb^2, I = pi Rb^4/4, J = 2 I, G = E/(2(1+nu))
#   kn = E A/L, ks = G A/L, kb = E I/L (bending), kt = G J/L (twist)
#   breaks when  sigma = -Fn/A + |Mb| Rb/I >= sigma_t   or   tau = |Fs|/A + |Mt| Rb/J >= tau_s
#   (Fn > 0 compressive).  YADE's CohFrictPhys has no such stress criterion (it only breaks on
#   normal force > a_n or shear force > a_s with a = C*min(R)^2, and treats moments as rolling
#   friction), so stiffnesses are overwritten per bond and the criterion is applied by a PyRunner.
#
# Geometry: supports = fixed facet cylinders, radius 1 mm, axis along y, at x = +-12.5 mm,
#   raised so that they just touch the nearest spheres (centres x = +-11.7 mm);
#   blade = box 0.5 mm (x) x 24 mm (y) x 5 mm (z) at x = 0, moved down at constant speed,
#   its lower corners start 5 um above the two middle spheres (x = +-0.9 mm).
import math, sys, time, json, os
from yade import utils, geom

kv = dict(a.split('=', 1) for a in sys.argv[1:] if '=' in a)
formula = kv.get('formula', 'A')
FA = dict(R=0.9, nl=28, nw=11, rho=4000., E=60e6, sig=2.9e6)
FB = dict(R=0.45, nl=56, nw=29, rho=7000., E=300e6, sig=4.5e6)
P = dict(FA if formula == 'A' else FB)
for k in ('R', 'rho', 'E', 'sig'):
	if k in kv: P[k] = float(kv[k])
for k in ('nl', 'nw'):
	if k in kv: P[k] = int(kv[k])
vblade = float(kv.get('vblade', 0.01))  # m/s (paper 1e-4)
mu_geom = float(kv.get('mu', 0.5))  # friction ribbon-supports/blade
Lspan = float(kv.get('span', 25.)) * 1e-3  # support axis distance
damp = 0.1  # Cundall local (non-viscous) damping of NewtonIntegrator

R = P['R'] * 1e-3
Rb = R
rho = P['rho']
Eb, nub = P['E'], 0.25
sig_t, tau_s = P['sig'], P['sig']
nw, nl = P['nw'], P['nl']
d = 2 * R
Rc = 1e-3  # support cylinder radius
bw = 0.5e-3  # blade thickness (x)
dt_default = 2e-6 * (R / 0.9e-3) * math.sqrt((rho / Eb) / (4000. / 60e6))
dtv = float(kv.get('dt', dt_default))
dz_max = float(kv.get('dzmax', 4.)) * 1e-3  # stop at this blade travel at the latest
chk = int(kv.get('chk', 10))
post = int(kv.get('post', 20000))
tag = kv.get('tag', '%s_v%g_E%g_s%g' % (formula, vblade, Eb, sig_t))

Gb = Eb / (2 * (1 + nub))
Lb = 2 * R
A = math.pi * Rb**2
I = math.pi * Rb**4 / 4
J = 2 * I
kn, ks = Eb * A / Lb, Gb * A / Lb
kb, kt = Eb * I / Lb, Gb * J / Lb

# --- materials: contact stiffness of non-bonded contacts from E = 60 MPa too (linear spring)
matS = O.materials.append(
        CohFrictMat(
                young=Eb,
                poisson=Gb / Eb,
                density=rho,
                frictionAngle=math.atan(0.5),
                isCohesive=True,
                momentRotationLaw=True,
                normalCohesion=1e30,
                shearCohesion=1e30,
                fragile=True,
                label='ribbon'
        )
)
matW = O.materials.append(
        CohFrictMat(
                young=Eb,
                poisson=Gb / Eb,
                density=7800,
                frictionAngle=math.atan(mu_geom),
                isCohesive=False,
                momentRotationLaw=False,
                label='steel'
        )
)

# --- ribbon
ids = {}
for i in range(nl):
	for j in range(nw):
		x = (i - (nl - 1) / 2.) * d
		y = (j - (nw - 1) / 2.) * d
		ids[(i, j)] = O.bodies.append(utils.sphere((x, y, 0), R, material=matS))
nsph = len(ids)

# --- supports (facet cylinders, axis along y)
xs = Lspan / 2
# nearest sphere centre to x = 12.5 mm on the inside
xc = [abs((i - (nl - 1) / 2.) * d) for i in range(nl)]
xnear = max(c for c in xc if c < xs + 1e-9)
zc = -math.sqrt((R + Rc * math.cos(math.pi / 48))**2 - (xs - xnear)**2)
sup = []
for sx in (-xs, xs):
	sup += O.bodies.append(
	        geom.facetCylinder((sx, 0, zc), Rc, 2 * nw * R + 10e-3, orientation=Quaternion((1, 0, 0), math.pi / 2), segmentsNumber=48, wallMask=4, material=matW)
	)
for b in sup:
	O.bodies[b].dynamic = False
# --- blade
xm = min(xc)  # 0.9 mm: the two middle spheres
zb_bottom = math.sqrt(R**2 - (xm - bw / 2)**2) + 5e-6
blade = O.bodies.append(utils.box((0, 0, zb_bottom + 2.5e-3), (bw / 2, nw * R + 2e-3, 2.5e-3), material=matW, fixed=True))
O.bodies[blade].state.vel = Vector3(0, 0, -vblade)

bonds = []
for i in range(nl):
	for j in range(nw):
		if i + 1 < nl: bonds.append((ids[(i, j)], ids[(i + 1, j)]))
		if j + 1 < nw: bonds.append((ids[(i, j)], ids[(i, j + 1)]))

ip2 = Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False, setCohesionOnNewContacts=True, label='ip2')
O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Box_Aabb()], label='collider'),
        InteractionLoop(
                [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Facet_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()], [ip2],
                [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=False, label='law')]
        ),
        NewtonIntegrator(damping=damp, gravity=(0, 0, -9.81), label='newton'),
        PyRunner(iterPeriod=chk, command='checkBonds()', label='breaker'),
        PyRunner(iterPeriod=100, command='record()', label='rec'),
]

# explicit bonds
for (a, b) in bonds:
	inter = utils.createInteraction(a, b)
	p = inter.phys
	p.kn, p.ks, p.kr, p.ktw = kn, ks, kb, kt
	p.normalAdhesion = 1e30
	p.shearAdhesion = 1e30
	p.momentRotationLaw = True
	p.maxRollPl = -1
	p.maxTwistPl = -1
	p.fragile = True
ip2.setCohesionOnNewContacts = False

# time step: 2 sqrt(m/k) estimate with rotations ~ 8e-6 s; use ~ 1/4
mS = rho * 4 / 3 * math.pi * R**3
O.dt = dtv

broken = []
hist = []
Fpeak = [0., 0.]
firstBreak = [None]


def bondStress(i):
	p = i.phys
	n = i.geom.normal
	Fn = p.normalForce.dot(n)  # > 0 compressive
	Fs = p.shearForce.norm()
	sig = -Fn / A + p.moment_bending.norm() * Rb / I
	tau = Fs / A + p.moment_twist.norm() * Rb / J
	return sig, tau


def checkBonds():
	global bonds
	keep = []
	for (a, b) in bonds:
		i = O.interactions[a, b]
		if not i.isReal:
			broken.append((O.iter, a, b, 'lost'))
			continue
		sig, tau = bondStress(i)
		if sig >= sig_t or tau >= tau_s:
			i.phys.cohesionBroken = True
			i.phys.normalAdhesion = 0
			i.phys.shearAdhesion = 0
			broken.append((O.iter, a, b, 'sig' if sig >= sig_t else 'tau'))
			if firstBreak[0] is None:
				O.engines[-2].iterPeriod = 10
				firstBreak[0] = (O.iter, O.time, O.forces.f(blade)[2], zb_bottom - O.bodies[blade].state.pos[2] + 2.5e-3)
		else:
			keep.append((a, b))
	bonds = keep


def record():
	F = O.forces.f(blade)[2]
	dz = (zb_bottom + 2.5e-3) - O.bodies[blade].state.pos[2]
	hist.append((O.time, dz, F, len(broken)))
	if F > Fpeak[0]: Fpeak[:] = [F, dz]
	if firstBreak[0] is not None and O.iter > firstBreak[0][0] + post: O.pause()


nmax = int(dz_max / vblade / O.dt)
t0 = time.time()
O.run(nmax, True)
wall = time.time() - t0
nsteps = O.iter
# sigma at mid-span from statics for this geometry: moment between the two loaded spheres
# M = F/2 (xnear - xm) -> F = nw sigma pi R^3 / (2 (xnear - xm))
Fnom = nw * sig_t * math.pi * Rb**3 / Lspan
Fgeo = nw * sig_t * math.pi * Rb**3 / (2 * (xnear - xm))
res = dict(
        code='yade 2023.02a',
        case=formula,
        params=P,
        tag=tag,
        threads=int(os.environ.get('OMP_NUM_THREADS', '1')),
        vblade=vblade,
        mu_geom=mu_geom,
        damping=damp,
        dt=O.dt,
        steps=nsteps,
        wall_s=wall,
        particles=nsph,
        pstep_per_s=nsph * nsteps / wall,
        F_peak=Fpeak[0],
        dz_at_peak=Fpeak[1],
        first_break=firstBreak[0],
        n_broken=len(broken),
        F_closed_form_nominal=Fnom,
        F_closed_form_geometry=Fgeo,
        span=Lspan,
        x_support_sphere=xnear,
        bonds_initial=len(broken) + len(bonds)
)
print('RESULT', json.dumps(res))
os.makedirs('out', exist_ok=True)
with open('out/caseAB_%s.json' % tag, 'w') as f:
	json.dump(res, f, indent=1)
with open('out/caseAB_%s_force.csv' % tag, 'w') as f:
	f.write('t,dz_blade,F_blade,n_broken\n')
	for h in hist:
		f.write('%g,%g,%g,%d\n' % h)
with open('out/caseAB_%s_broken.csv' % tag, 'w') as f:
	f.write('iter,id1,id2,mode\n')
	for b in broken:
		f.write('%d,%d,%d,%s\n' % b)
