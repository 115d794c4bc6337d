# A constructed twin for the authority search's known answer (not a real aircraft): constant
# stability-axis derivatives with no side force and no rolling moment from sideslip or the
# rudder, so a steady-heading sideslip needs wings level and a rudder of -Cnb beta / Cndr, and
# the rudder power that just holds a sideslip beta at full deflection is Cndr = -Cnb beta / 25 deg.
hqkit_model: 1
name: yaw-test
description: constructed twin-engine test model (minimum-authority known answer)
positions: body
atmosphere: isa
reference:
  area: 120 m^2
  span: 34 m
  chord: 4 m
  mac_leading_edge: [0 m, 0 m, 0 m]
engines:
  - name: left
    position: [0 m, -5.5 m, 0 m]
    thrust: {model: lapse, static_thrust: 120 kN, bypass_ratio: 5}
    dynamics: {model: first-order, time_constant: 0.5 s}
  - name: right
    position: [0 m, 5.5 m, 0 m]
    thrust: {model: lapse, static_thrust: 120 kN, bypass_ratio: 5}
    dynamics: {model: first-order, time_constant: 0.5 s}
effectors:
  - {name: elevator, min: -25 deg, max: 25 deg, dynamics: {order: 1, time_constant: 0.05 s}}
  - {name: aileron, min: -20 deg, max: 20 deg, dynamics: {order: 1, time_constant: 0.05 s}}
  - {name: rudder, min: -25 deg, max: 25 deg, dynamics: {order: 1, time_constant: 0.05 s}}
mass_cases:
  - name: nominal
    mass: 60000 kg
    cg_mac: 0.25
    inertia: {Ixx: 1.5e6 kg*m^2, Iyy: 3.0e6 kg*m^2, Izz: 4.3e6 kg*m^2, Ixz: 0 kg*m^2}
aerodynamics:
  axes: stability
  reference_point_mac: 0.25
  coefficients:
    CD:
      - {name: CD0, value: 0.025}
      - {name: CDa2, value: 0.8, times: alpha^2}
    CL:
      - {name: CL0, value: 0.2}
      - {name: CLa, value: 5.0, times: alpha}
      - {name: CLde, value: 0.4, times: elevator}
      - {name: CLq, value: 6.0, times: q_hat}
    Cl:
      - {name: Clda, value: 0.15, times: aileron}
      - {name: Clp, value: -0.45, times: p_hat}
    Cm:
      - {name: Cm0, value: 0.05}
      - {name: Cma, value: -1.2, times: alpha}
      - {name: Cmde, value: -1.5, times: elevator}
      - {name: Cmq, value: -15, times: q_hat}
    Cn:
      - {name: Cnb, value: 0.12, times: beta}
      - {name: Cndr, value: -0.09, times: rudder}
      - {name: Cnr, value: -0.2, times: r_hat}
