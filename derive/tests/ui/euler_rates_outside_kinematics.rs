kanegen_derive::model! {
    name body;
    title "A free rigid body";
    inertial N, origin O;
    parameter m "kg", I "kg m^2";
    coordinates x "m", y "m", z "m", phi "rad", theta "rad", psi "rad";
    speeds u "m/s", v "m/s", w "m/s", p "rad/s", q "rad/s", r "rad/s";
    frame B = sequence(N, z psi, y theta, x phi) with angular velocity [p, q, r];
    point G with velocity [u, v, w] in B;
    body b { mass: m, centre: G, frame: B, inertia: diag(I, I, I) in B }
    kinematics {
        dot([x, y, z]) = velocity(G) in N;
        dot([phi, theta, psi]) = euler_rates(B);
    }
    output rates = dot(euler_rates(B), N.x);
    kinematics {
    }
}

fn main() {}
