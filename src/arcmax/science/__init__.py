"""Results beyond the paper, computed from the engine: the Findings.

- :mod:`arcmax.science.weak_drag`: the first-order weak-drag law ``theta* = theta0 + c1(p) beta``
  by perturbation of the vacuum flight, ``c2(p)`` from the engine, and the critical exponent(s)
  where ``c1`` changes sign.
- :mod:`arcmax.science.asymptotics`: what ``theta*`` does as ``beta -> infinity``.
- :mod:`arcmax.science.convergence`: how polynomial fits of ``L(theta)`` converge to ``theta*``.
- :mod:`arcmax.science.approx`: a closed-form approximation ``approx_theta_max(p, beta)``.
- :mod:`arcmax.science.findings`: the Findings section of a study's report, in parts:
  :mod:`~arcmax.science.findings_weak`, :mod:`~arcmax.science.findings_strong`,
  :mod:`~arcmax.science.findings_convergence`, :mod:`~arcmax.science.findings_study`, and
  their formatting, :mod:`~arcmax.science.findings_format`.
"""
