# Steinhardt q_l, w_l, q-bar and the connection number (GSL: Legendre
# functions and Wigner 3j symbols).
granvdw_family(order SOURCES steinhardt.cpp connection.cpp PUBLIC granvdw_frame PRIVATE GSL::gsl)
