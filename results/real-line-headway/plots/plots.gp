# Campaign 'real-line-headway': run `gnuplot plots.gp` in this folder.

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "energy.png"
reset
set multiplot title "Energy J1 + J2 against follower.depart [s]: real-line-headway"
set xlabel "follower.depart [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 1 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
unset multiplot
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "energy.svg"
reset
set multiplot title "Energy J1 + J2 against follower.depart [s]: real-line-headway"
set xlabel "follower.depart [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 1 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
unset multiplot
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "convergence.png"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: real-line-headway"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "convergence.svg"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: real-line-headway"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.800665145599003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.800665145599003 to 6,3.750043631469665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.750043631469665 to 8,4.699422117340327 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.699422117340327 to 10,5.648800603210988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.648800603210988 to 12,6.5981790890816505 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.5981790890816505 to 14,7.547557574952312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.547557574952312 to 16,8.496936060822973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.496936060822973 to 18,9.446314546693635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.446314546693635 to 20,10.3956930325643 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.3956930325643 to 22,11.345071518434962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.345071518434962 to 24,12.294450004305624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.294450004305624 to 30,15.151883415541665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.151883415541665 to 32,16.214347028388875 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.214347028388875 to 34,17.288532651909644 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.288532651909644 to 36,18.362718275430417 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.362718275430417 to 38,19.436903898951183 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.436903898951183 to 40,20.513414522801046 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.513414522801046 to 42,21.671854391735916 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.671854391735916 to 44,22.970309410847243 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.970309410847243 to 46,24.443476944989104 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.443476944989104 to 48,26.14407832051431 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14407832051431 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8 to 2,3.09682750858123 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.09682750858123 to 4,4.192842543451727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.192842543451727 to 6,5.288857578322223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.288857578322223 to 8,6.38487261319272 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.38487261319272 to 10,7.4808876480632165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.4808876480632165 to 12,8.576902682933712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.576902682933712 to 14,9.672917717804209 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.672917717804209 to 16,10.768932752674706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.768932752674706 to 18,11.864947787545201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.864947787545201 to 20,12.960962822415699 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.960962822415699 to 22,14.056977857286196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.056977857286196 to 24,15.151883415541668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.151883415541668 to 30,18.153020352909223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.153020352909223 to 32,19.153066609016392 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.153066609016392 to 34,20.153112865123557 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.153112865123557 to 36,21.153159121230722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.153159121230722 to 38,22.153205377337887 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.153205377337887 to 40,23.153251633445052 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.153251633445052 to 42,24.153297889552217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.153297889552217 to 44,25.206073057709737 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.206073057709737 to 46,26.442190979160255 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.442190979160255 to 48,27.931820092864697 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.931820092864697 to 48.531,28.525738826862387 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.800665145599003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.800665145599003 to 6,3.750043631469665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.750043631469665 to 8,4.699422117340327 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.699422117340327 to 10,5.648800603210988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.648800603210988 to 12,6.5981790890816505 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.5981790890816505 to 14,7.547557574952312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.547557574952312 to 16,8.496936060822973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.496936060822973 to 18,9.446314546693635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.446314546693635 to 20,10.3956930325643 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.3956930325643 to 22,11.345071518434962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.345071518434962 to 24,12.294450004305624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.294450004305624 to 30,15.151883415541665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.151883415541665 to 32,16.214347028388875 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.214347028388875 to 34,17.288532651909644 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.288532651909644 to 36,18.362718275430417 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.362718275430417 to 38,19.436903898951183 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.436903898951183 to 40,20.513414522801046 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.513414522801046 to 42,21.671854391735916 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.671854391735916 to 44,22.970309410847243 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.970309410847243 to 46,24.443476944989104 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.443476944989104 to 48,26.14407832051431 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14407832051431 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8 to 2,3.09682750858123 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.09682750858123 to 4,4.192842543451727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.192842543451727 to 6,5.288857578322223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.288857578322223 to 8,6.38487261319272 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.38487261319272 to 10,7.4808876480632165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.4808876480632165 to 12,8.576902682933712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.576902682933712 to 14,9.672917717804209 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.672917717804209 to 16,10.768932752674706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.768932752674706 to 18,11.864947787545201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.864947787545201 to 20,12.960962822415699 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.960962822415699 to 22,14.056977857286196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.056977857286196 to 24,15.151883415541668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.151883415541668 to 30,18.153020352909223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.153020352909223 to 32,19.153066609016392 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.153066609016392 to 34,20.153112865123557 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.153112865123557 to 36,21.153159121230722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.153159121230722 to 38,22.153205377337887 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.153205377337887 to 40,23.153251633445052 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.153251633445052 to 42,24.153297889552217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.153297889552217 to 44,25.206073057709737 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.206073057709737 to 46,26.442190979160255 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.442190979160255 to 48,27.931820092864697 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.931820092864697 to 48.531,28.525738826862387 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8008944507535802 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8008944507535802 to 6,3.751687736563783 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.751687736563783 to 8,4.702481022373986 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.702481022373986 to 10,5.653274308184189 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.653274308184189 to 12,6.604067593994391 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.604067593994391 to 14,7.554860879804594 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.554860879804594 to 16,8.505654165614796 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.505654165614796 to 18,9.456447451425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.456447451425 to 20,10.407240737235202 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.407240737235202 to 22,11.358034023045404 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.358034023045404 to 24,12.308827308855605 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.308827308855605 to 30,15.17005266502219 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.17005266502219 to 32,16.231285514009123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.231285514009123 to 34,17.303602681448453 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.303602681448453 to 36,18.375919848887783 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.375919848887783 to 38,19.448237016327106 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.448237016327106 to 40,20.52298176276793 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.52298176276793 to 42,21.67988884561759 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.67988884561759 to 44,22.97646404507093 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.97646404507093 to 46,24.447244451080635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.447244451080635 to 48,26.14465886350578 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14465886350578 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8333333333333333 to 2,3.129213127057589 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.129213127057589 to 4,4.223930461282156 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.223930461282156 to 6,5.318647795506723 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.318647795506723 to 8,6.41336512973129 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.41336512973129 to 10,7.508082463955858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.508082463955858 to 12,8.602799798180426 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.602799798180426 to 14,9.697517132404993 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.697517132404993 to 16,10.792234466629562 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.792234466629562 to 18,11.88695180085413 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.88695180085413 to 20,12.981669135078699 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.981669135078699 to 22,14.076386469303266 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.076386469303266 to 24,15.170052665022196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.170052665022196 to 30,18.174711462342923 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.174711462342923 to 32,19.175948302685683 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.175948302685683 to 34,20.177185143028442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.177185143028442 to 36,21.1784219833712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.1784219833712 to 38,22.17965882371396 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.17965882371396 to 40,23.18089566405672 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.18089566405672 to 42,24.18213250439948 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.18213250439948 to 44,25.23593044496956 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.23593044496956 to 46,26.473318689959186 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.473318689959186 to 48,27.964739076708508 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.964739076708508 to 48.531,28.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8008944507535802 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8008944507535802 to 6,3.751687736563783 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.751687736563783 to 8,4.702481022373986 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.702481022373986 to 10,5.653274308184189 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.653274308184189 to 12,6.604067593994391 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.604067593994391 to 14,7.554860879804594 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.554860879804594 to 16,8.505654165614796 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.505654165614796 to 18,9.456447451425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.456447451425 to 20,10.407240737235202 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.407240737235202 to 22,11.358034023045404 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.358034023045404 to 24,12.308827308855605 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.308827308855605 to 30,15.17005266502219 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.17005266502219 to 32,16.231285514009123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.231285514009123 to 34,17.303602681448453 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.303602681448453 to 36,18.375919848887783 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.375919848887783 to 38,19.448237016327106 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.448237016327106 to 40,20.52298176276793 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.52298176276793 to 42,21.67988884561759 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.67988884561759 to 44,22.97646404507093 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.97646404507093 to 46,24.447244451080635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.447244451080635 to 48,26.14465886350578 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14465886350578 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8333333333333333 to 2,3.129213127057589 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.129213127057589 to 4,4.223930461282156 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.223930461282156 to 6,5.318647795506723 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.318647795506723 to 8,6.41336512973129 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.41336512973129 to 10,7.508082463955858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.508082463955858 to 12,8.602799798180426 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.602799798180426 to 14,9.697517132404993 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.697517132404993 to 16,10.792234466629562 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.792234466629562 to 18,11.88695180085413 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.88695180085413 to 20,12.981669135078699 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.981669135078699 to 22,14.076386469303266 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.076386469303266 to 24,15.170052665022196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.170052665022196 to 30,18.174711462342923 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.174711462342923 to 32,19.175948302685683 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.175948302685683 to 34,20.177185143028442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.177185143028442 to 36,21.1784219833712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.1784219833712 to 38,22.17965882371396 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.17965882371396 to 40,23.18089566405672 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.18089566405672 to 42,24.18213250439948 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.18213250439948 to 44,25.23593044496956 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.23593044496956 to 46,26.473318689959186 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.473318689959186 to 48,27.964739076708508 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.964739076708508 to 48.531,28.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.80152937542664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.80152937542664 to 6,3.7558532240410534 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7558532240410534 to 8,4.710177072655466 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.710177072655466 to 10,5.664500921269879 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.664500921269879 to 12,6.618824769884293 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.618824769884293 to 14,7.573148618498706 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.573148618498706 to 16,8.52747246711312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.52747246711312 to 18,9.481796315727532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.481796315727532 to 20,10.436120164341945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.436120164341945 to 22,11.390444012956356 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.390444012956356 to 24,12.34476786157077 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.34476786157077 to 30,15.215498411999414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.215498411999414 to 32,16.273573801793432 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.273573801793432 to 34,17.341226185470667 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.341226185470667 to 36,18.408878569147905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.408878569147905 to 38,19.476530952825144 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.476530952825144 to 40,20.546875841171136 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.546875841171136 to 42,21.699947099229483 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.699947099229483 to 44,22.99182095528898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.99182095528898 to 46,24.45663646336973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.45663646336973 to 48,26.146097630959893 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.146097630959893 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.9166666666666667 to 2,3.21018424490139 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.21018424490139 to 4,4.301659410417288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.301659410417288 to 6,5.393134575933186 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.393134575933186 to 8,6.484609741449085 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.484609741449085 to 10,7.576084906964983 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.576084906964983 to 12,8.667560072480882 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.667560072480882 to 14,9.75903523799678 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.75903523799678 to 16,10.85051040351268 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.85051040351268 to 18,11.941985569028578 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.941985569028578 to 20,13.033460734544475 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.033460734544475 to 22,14.124935900060374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.124935900060374 to 24,15.215498411999418 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.215498411999418 to 30,18.22896064319885 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.22896064319885 to 32,19.23317172208874 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.23317172208874 to 34,20.237382800978633 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.237382800978633 to 36,21.24159387986852 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.24159387986852 to 38,22.245804958758413 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.245804958758413 to 40,23.250016037648304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.250016037648304 to 42,24.254227116538193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.254227116538193 to 44,25.310580067763446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.310580067763446 to 46,26.551139011644064 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.551139011644064 to 48,28.047034193323654 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.047034193323654 to 48.531,28.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.80152937542664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.80152937542664 to 6,3.7558532240410534 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7558532240410534 to 8,4.710177072655466 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.710177072655466 to 10,5.664500921269879 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.664500921269879 to 12,6.618824769884293 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.618824769884293 to 14,7.573148618498706 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.573148618498706 to 16,8.52747246711312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.52747246711312 to 18,9.481796315727532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.481796315727532 to 20,10.436120164341945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.436120164341945 to 22,11.390444012956356 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.390444012956356 to 24,12.34476786157077 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.34476786157077 to 30,15.215498411999414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.215498411999414 to 32,16.273573801793432 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.273573801793432 to 34,17.341226185470667 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.341226185470667 to 36,18.408878569147905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.408878569147905 to 38,19.476530952825144 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.476530952825144 to 40,20.546875841171136 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.546875841171136 to 42,21.699947099229483 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.699947099229483 to 44,22.99182095528898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.99182095528898 to 46,24.45663646336973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.45663646336973 to 48,26.146097630959893 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.146097630959893 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.9166666666666667 to 2,3.21018424490139 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.21018424490139 to 4,4.301659410417288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.301659410417288 to 6,5.393134575933186 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.393134575933186 to 8,6.484609741449085 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.484609741449085 to 10,7.576084906964983 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.576084906964983 to 12,8.667560072480882 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.667560072480882 to 14,9.75903523799678 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.75903523799678 to 16,10.85051040351268 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.85051040351268 to 18,11.941985569028578 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.941985569028578 to 20,13.033460734544475 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.033460734544475 to 22,14.124935900060374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.124935900060374 to 24,15.215498411999418 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.215498411999418 to 30,18.22896064319885 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.22896064319885 to 32,19.23317172208874 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.23317172208874 to 34,20.237382800978633 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.237382800978633 to 36,21.24159387986852 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.24159387986852 to 38,22.245804958758413 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.245804958758413 to 40,23.250016037648304 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.250016037648304 to 42,24.254227116538193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.254227116538193 to 44,25.310580067763446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.310580067763446 to 46,26.551139011644064 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.551139011644064 to 48,28.047034193323654 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.047034193323654 to 48.531,28.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8022503551228852 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8022503551228852 to 6,3.7600954929783486 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7600954929783486 to 8,4.717940630833811 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.717940630833811 to 10,5.675785768689275 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.675785768689275 to 12,6.633630906544738 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.633630906544738 to 14,7.591476044400201 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.591476044400201 to 16,8.549321182255664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.549321182255664 to 18,9.507166320111128 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.507166320111128 to 20,10.465011457966591 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.465011457966591 to 22,11.422856595822054 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.422856595822054 to 24,12.380701733677517 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.380701733677517 to 30,15.260974507273565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.260974507273565 to 32,16.31577971491962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.31577971491962 to 34,17.37877633691095 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.37877633691095 to 36,18.441772958902277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.441772958902277 to 38,19.504769580893605 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.504769580893605 to 40,20.570735543423392 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.570735543423392 to 42,21.719965501312956 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.719965501312956 to 44,23.007135496893934 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.007135496893934 to 46,24.465990317485858 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.465990317485858 to 48,26.147518413903608 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.147518413903608 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2 to 2,3.2911653949184787 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2911653949184787 to 4,4.379401182335443 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.379401182335443 to 6,5.467636969752408 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.467636969752408 to 8,6.5558727571693725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.5558727571693725 to 10,7.644108544586337 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.644108544586337 to 12,8.7323443320033 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.7323443320033 to 14,9.820580119420265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.820580119420265 to 16,10.908815906837228 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.908815906837228 to 18,11.997051694254193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.997051694254193 to 20,13.085287481671156 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.085287481671156 to 22,14.17352326908812 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.17352326908812 to 24,15.260974507273561 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.260974507273561 to 30,18.283238921421106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.283238921421106 to 32,19.290421219292753 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.290421219292753 to 34,20.297603517164404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.297603517164404 to 36,21.30478581503605 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.30478581503605 to 38,22.3119681129077 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.3119681129077 to 40,23.319150410779347 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.319150410779347 to 42,24.326332708650998 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.326332708650998 to 44,25.385238078060205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.385238078060205 to 46,26.628960583209615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.628960583209615 to 48,28.12932593839936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.12932593839936 to 48.531,28.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8022503551228852 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8022503551228852 to 6,3.7600954929783486 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7600954929783486 to 8,4.717940630833811 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.717940630833811 to 10,5.675785768689275 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.675785768689275 to 12,6.633630906544738 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.633630906544738 to 14,7.591476044400201 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.591476044400201 to 16,8.549321182255664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.549321182255664 to 18,9.507166320111128 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.507166320111128 to 20,10.465011457966591 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.465011457966591 to 22,11.422856595822054 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.422856595822054 to 24,12.380701733677517 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.380701733677517 to 30,15.260974507273565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.260974507273565 to 32,16.31577971491962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.31577971491962 to 34,17.37877633691095 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.37877633691095 to 36,18.441772958902277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.441772958902277 to 38,19.504769580893605 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.504769580893605 to 40,20.570735543423392 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.570735543423392 to 42,21.719965501312956 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.719965501312956 to 44,23.007135496893934 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.007135496893934 to 46,24.465990317485858 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.465990317485858 to 48,26.147518413903608 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.147518413903608 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2 to 2,3.2911653949184787 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2911653949184787 to 4,4.379401182335443 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.379401182335443 to 6,5.467636969752408 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.467636969752408 to 8,6.5558727571693725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.5558727571693725 to 10,7.644108544586337 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.644108544586337 to 12,8.7323443320033 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.7323443320033 to 14,9.820580119420265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.820580119420265 to 16,10.908815906837228 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.908815906837228 to 18,11.997051694254193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.997051694254193 to 20,13.085287481671156 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.085287481671156 to 22,14.17352326908812 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.17352326908812 to 24,15.260974507273561 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.260974507273561 to 30,18.283238921421106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.283238921421106 to 32,19.290421219292753 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.290421219292753 to 34,20.297603517164404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.297603517164404 to 36,21.30478581503605 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.30478581503605 to 38,22.3119681129077 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.3119681129077 to 40,23.319150410779347 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.319150410779347 to 42,24.326332708650998 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.326332708650998 to 44,25.385238078060205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.385238078060205 to 46,26.628960583209615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.628960583209615 to 48,28.12932593839936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.12932593839936 to 48.531,28.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8039404610175462 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8039404610175462 to 6,3.7687993384777445 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7687993384777445 to 8,4.733658215937944 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.733658215937944 to 10,5.698517093398142 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.698517093398142 to 12,6.6633759708583415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.6633759708583415 to 14,7.628234848318541 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.628234848318541 to 16,8.59309372577874 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.59309372577874 to 18,9.557952603238938 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.557952603238938 to 20,10.522811480699138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.522811480699138 to 22,11.487670358159336 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.487670358159336 to 24,12.452529235619535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.452529235619535 to 30,15.352000085521732 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.352000085521732 to 32,16.399938833587708 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.399938833587708 to 34,17.4536515292449 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.4536515292449 to 36,18.507364224902094 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.507364224902094 to 38,19.561076920559287 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.561076920559287 to 40,20.61834730560299 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.61834730560299 to 42,21.759879111354262 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.759879111354262 to 44,23.03763489844221 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.03763489844221 to 46,24.48458220451217 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.48458220451217 to 48,26.150305780446043 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.150305780446043 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.1666666666666665 to 2,3.4531569763301957 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.4531569763301957 to 4,4.534920788383221 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.534920788383221 to 6,5.616684600436248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.616684600436248 to 8,6.698448412489274 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.698448412489274 to 10,7.7802122245423 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.7802122245423 to 12,8.861976036595328 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.861976036595328 to 14,9.943739848648354 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.943739848648354 to 16,11.02550366070138 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.02550366070138 to 18,12.107267472754407 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.107267472754407 to 20,13.189031284807433 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.189031284807433 to 22,14.270795096860459 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.270795096860459 to 24,15.352000085548212 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.352000085548212 to 30,18.39186937702965 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.39186937702965 to 32,19.404986438305574 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.404986438305574 to 34,20.4181034995815 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.4181034995815 to 36,21.43122056085742 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.43122056085742 to 38,22.444337622133343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.444337622133343 to 40,23.457454683409267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.457454683409267 to 42,24.47057174468519 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.47057174468519 to 44,25.53457545172217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.53457545172217 to 46,26.78460512204935 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.78460512204935 to 48,28.29389896894163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.29389896894163 to 48.531,28.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8039404610175462 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8039404610175462 to 6,3.7687993384777445 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7687993384777445 to 8,4.733658215937944 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.733658215937944 to 10,5.698517093398142 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.698517093398142 to 12,6.6633759708583415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.6633759708583415 to 14,7.628234848318541 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.628234848318541 to 16,8.59309372577874 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.59309372577874 to 18,9.557952603238938 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.557952603238938 to 20,10.522811480699138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.522811480699138 to 22,11.487670358159336 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.487670358159336 to 24,12.452529235619535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.452529235619535 to 30,15.352000085521732 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.352000085521732 to 32,16.399938833587708 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.399938833587708 to 34,17.4536515292449 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.4536515292449 to 36,18.507364224902094 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.507364224902094 to 38,19.561076920559287 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.561076920559287 to 40,20.61834730560299 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.61834730560299 to 42,21.759879111354262 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.759879111354262 to 44,23.03763489844221 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.03763489844221 to 46,24.48458220451217 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.48458220451217 to 48,26.150305780446043 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.150305780446043 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.1666666666666665 to 2,3.4531569763301957 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.4531569763301957 to 4,4.534920788383221 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.534920788383221 to 6,5.616684600436248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.616684600436248 to 8,6.698448412489274 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.698448412489274 to 10,7.7802122245423 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.7802122245423 to 12,8.861976036595328 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.861976036595328 to 14,9.943739848648354 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.943739848648354 to 16,11.02550366070138 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.02550366070138 to 18,12.107267472754407 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.107267472754407 to 20,13.189031284807433 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.189031284807433 to 22,14.270795096860459 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.270795096860459 to 24,15.352000085548212 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.352000085548212 to 30,18.39186937702965 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.39186937702965 to 32,19.404986438305574 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.404986438305574 to 34,20.4181034995815 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.4181034995815 to 36,21.43122056085742 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.43122056085742 to 38,22.444337622133343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.444337622133343 to 40,23.457454683409267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.457454683409267 to 42,24.47057174468519 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.47057174468519 to 44,25.53457545172217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.53457545172217 to 46,26.78460512204935 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.78460512204935 to 48,28.29389896894163 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.29389896894163 to 48.531,28.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.805945311158494 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.805945311158494 to 6,3.777777923842862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.777777923842862 to 8,4.74961053652723 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.74961053652723 to 10,5.7214431492115985 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.7214431492115985 to 12,6.693275761895967 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.693275761895967 to 14,7.665108374580336 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.665108374580336 to 16,8.636940987264703 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.636940987264703 to 18,9.608773599949071 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.608773599949071 to 20,10.580606212633437 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.580606212633437 to 22,11.552438825317806 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.552438825317806 to 24,12.524271438002172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.524271438002172 to 30,15.443096568427263 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.443096568427263 to 32,16.48375356369204 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.48375356369204 to 34,17.528219807719232 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.528219807719232 to 36,18.572686051746427 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.572686051746427 to 38,19.61715229577362 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.61715229577362 to 40,20.66580908401005 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.66580908401005 to 42,21.799623303557365 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.799623303557365 to 44,23.06795780519229 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.06795780519229 to 46,24.503017858642718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.503017858642718 to 48,26.153020541493326 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.153020541493326 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.3333333333333335 to 2,3.6151864484667677 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.6151864484667677 to 4,4.690484890441177 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.690484890441177 to 6,5.765783332415586 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.765783332415586 to 8,6.841081774389995 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.841081774389995 to 10,7.916380216364404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.916380216364404 to 12,8.991678658338815 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.991678658338815 to 14,10.066977100313222 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.066977100313222 to 16,11.142275542287631 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.142275542287631 to 18,12.21757398426204 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.21757398426204 to 20,13.29287242623645 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.29287242623645 to 22,14.368170868210859 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.368170868210859 to 24,15.443096568432246 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.443096568432246 to 30,18.500577995615814 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.500577995615814 to 32,19.519621694049693 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.519621694049693 to 34,20.53866539248357 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.53866539248357 to 36,21.55770909091745 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.55770909091745 to 38,22.576752789351325 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.576752789351325 to 40,23.595796487785204 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.595796487785204 to 42,24.61484018621908 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.61484018621908 to 44,25.683935524772135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.683935524772135 to 46,26.94024794727197 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.94024794727197 to 48,28.458457525723496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.458457525723496 to 48.531,29.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.805945311158494 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.805945311158494 to 6,3.777777923842862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.777777923842862 to 8,4.74961053652723 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.74961053652723 to 10,5.7214431492115985 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.7214431492115985 to 12,6.693275761895967 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.693275761895967 to 14,7.665108374580336 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.665108374580336 to 16,8.636940987264703 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.636940987264703 to 18,9.608773599949071 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.608773599949071 to 20,10.580606212633437 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.580606212633437 to 22,11.552438825317806 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.552438825317806 to 24,12.524271438002172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.524271438002172 to 30,15.443096568427263 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.443096568427263 to 32,16.48375356369204 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.48375356369204 to 34,17.528219807719232 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.528219807719232 to 36,18.572686051746427 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.572686051746427 to 38,19.61715229577362 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.61715229577362 to 40,20.66580908401005 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.66580908401005 to 42,21.799623303557365 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.799623303557365 to 44,23.06795780519229 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.06795780519229 to 46,24.503017858642718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.503017858642718 to 48,26.153020541493326 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.153020541493326 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.3333333333333335 to 2,3.6151864484667677 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.6151864484667677 to 4,4.690484890441177 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.690484890441177 to 6,5.765783332415586 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.765783332415586 to 8,6.841081774389995 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.841081774389995 to 10,7.916380216364404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.916380216364404 to 12,8.991678658338815 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.991678658338815 to 14,10.066977100313222 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.066977100313222 to 16,11.142275542287631 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.142275542287631 to 18,12.21757398426204 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.21757398426204 to 20,13.29287242623645 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.29287242623645 to 22,14.368170868210859 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.368170868210859 to 24,15.443096568432246 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.443096568432246 to 30,18.500577995615814 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.500577995615814 to 32,19.519621694049693 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.519621694049693 to 34,20.53866539248357 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.53866539248357 to 36,21.55770909091745 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.55770909091745 to 38,22.576752789351325 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.576752789351325 to 40,23.595796487785204 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.595796487785204 to 42,24.61484018621908 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.61484018621908 to 44,25.683935524772135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.683935524772135 to 46,26.94024794727197 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.94024794727197 to 48,28.458457525723496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.458457525723496 to 48.531,29.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8082462854445565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8082462854445565 to 6,3.7870107280094163 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7870107280094163 to 8,4.765775170574276 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.765775170574276 to 10,5.744539613139136 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.744539613139136 to 12,6.723304055703996 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.723304055703996 to 14,7.702068498268856 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.702068498268856 to 16,8.680832940833715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.680832940833715 to 18,9.659597383398575 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.659597383398575 to 20,10.638361825963436 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.638361825963436 to 22,11.617126268528295 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.617126268528295 to 24,12.595890711093155 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.595890711093155 to 30,15.534231952339336 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.534231952339336 to 32,16.567214667303904 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.567214667303904 to 34,17.602472781341557 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.602472781341557 to 36,18.63773089537921 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.63773089537921 to 38,19.672989009416863 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.672989009416863 to 40,20.71311297105361 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.71311297105361 to 42,21.839191778180307 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.839191778180307 to 44,23.098099848425434 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.098099848425434 to 46,24.521295084469667 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.521295084469667 to 48,26.15566228887808 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15566228887808 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.5 to 2,3.7772525259980387 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.7772525259980387 to 4,4.846089312517886 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.846089312517886 to 6,5.914926099037733 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.914926099037733 to 8,6.983762885557581 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.983762885557581 to 10,8.052599672077427 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.052599672077427 to 12,9.121436458597275 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.121436458597275 to 14,10.19027324511712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.19027324511712 to 16,11.259110031636968 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.259110031636968 to 18,12.327946818156816 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.327946818156816 to 20,13.396783604676664 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.396783604676664 to 22,14.465620391196511 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.465620391196511 to 24,15.534231952332084 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.534231952332084 to 30,18.609340654356703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.609340654356703 to 32,19.63430535784808 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.63430535784808 to 34,20.65927006133946 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.65927006133946 to 36,21.684234764830837 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.684234764830837 to 38,22.709199468322215 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.709199468322215 to 40,23.734164171813593 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.734164171813593 to 42,24.75912887530497 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.75912887530497 to 44,25.833311461344667 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.833311461344667 to 46,27.095884801957023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.095884801957023 to 48,28.6230009573994 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.6230009573994 to 48.531,29.225738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8082462854445565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8082462854445565 to 6,3.7870107280094163 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7870107280094163 to 8,4.765775170574276 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.765775170574276 to 10,5.744539613139136 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.744539613139136 to 12,6.723304055703996 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.723304055703996 to 14,7.702068498268856 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.702068498268856 to 16,8.680832940833715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.680832940833715 to 18,9.659597383398575 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.659597383398575 to 20,10.638361825963436 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.638361825963436 to 22,11.617126268528295 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.617126268528295 to 24,12.595890711093155 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.595890711093155 to 30,15.534231952339336 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.534231952339336 to 32,16.567214667303904 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.567214667303904 to 34,17.602472781341557 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.602472781341557 to 36,18.63773089537921 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.63773089537921 to 38,19.672989009416863 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.672989009416863 to 40,20.71311297105361 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.71311297105361 to 42,21.839191778180307 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.839191778180307 to 44,23.098099848425434 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.098099848425434 to 46,24.521295084469667 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.521295084469667 to 48,26.15566228887808 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15566228887808 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.5 to 2,3.7772525259980387 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.7772525259980387 to 4,4.846089312517886 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.846089312517886 to 6,5.914926099037733 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.914926099037733 to 8,6.983762885557581 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.983762885557581 to 10,8.052599672077427 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.052599672077427 to 12,9.121436458597275 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.121436458597275 to 14,10.19027324511712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.19027324511712 to 16,11.259110031636968 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.259110031636968 to 18,12.327946818156816 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.327946818156816 to 20,13.396783604676664 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.396783604676664 to 22,14.465620391196511 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.465620391196511 to 24,15.534231952332084 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.534231952332084 to 30,18.609340654356703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.609340654356703 to 32,19.63430535784808 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.63430535784808 to 34,20.65927006133946 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.65927006133946 to 36,21.684234764830837 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.684234764830837 to 38,22.709199468322215 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.709199468322215 to 40,23.734164171813593 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.734164171813593 to 42,24.75912887530497 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.75912887530497 to 44,25.833311461344667 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.833311461344667 to 46,27.095884801957023 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.095884801957023 to 48,28.6230009573994 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.6230009573994 to 48.531,29.225738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8108255356908614 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8108255356908614 to 6,3.796477977057378 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.796477977057378 to 8,4.782130418423894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.782130418423894 to 10,5.767782859790411 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.767782859790411 to 12,6.753435301156927 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.753435301156927 to 14,7.739087742523442 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.739087742523442 to 16,8.72474018388996 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.72474018388996 to 18,9.710392625256477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.710392625256477 to 20,10.696045066622993 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.696045066622993 to 22,11.68169750798951 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.68169750798951 to 24,12.667349949356028 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.667349949356028 to 30,15.625374785363624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.625374785363624 to 32,16.650312742548252 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.650312742548252 to 34,17.67640191228825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.67640191228825 to 36,18.70249108202824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.70249108202824 to 38,19.728580251768232 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.728580251768232 to 40,20.760250987637164 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.760250987637164 to 42,21.878578199449233 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.878578199449233 to 44,23.128056652031393 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.128056652031393 to 46,24.53941169372583 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.53941169372583 to 48,26.158230620700653 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.158230620700653 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.6666666666666665 to 2,3.939354046530913 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.939354046530913 to 4,5.001730052446663 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.001730052446663 to 6,6.064106058362414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.064106058362414 to 8,7.126482064278165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.126482064278165 to 10,8.188858070193916 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.188858070193916 to 12,9.251234076109666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.251234076109666 to 14,10.313610082025416 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.313610082025416 to 16,11.375986087941167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.375986087941167 to 18,12.438362093856917 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.438362093856917 to 20,13.500738099772667 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.500738099772667 to 22,14.563114105688417 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.563114105688417 to 24,15.625374785363341 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.625374785363341 to 30,18.718133731027244 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.718133731027244 to 32,19.749016249498496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.749016249498496 to 34,20.77989876796975 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.77989876796975 to 36,21.810781286441003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.810781286441003 to 38,22.841663804912255 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.841663804912255 to 40,23.87254632338351 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.87254632338351 to 42,24.903428841854762 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.903428841854762 to 44,25.982696569652752 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.982696569652752 to 46,27.251511493540253 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.251511493540253 to 48,28.787528597885444 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.787528597885444 to 48.531,29.392405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8108255356908614 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8108255356908614 to 6,3.796477977057378 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.796477977057378 to 8,4.782130418423894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.782130418423894 to 10,5.767782859790411 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.767782859790411 to 12,6.753435301156927 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.753435301156927 to 14,7.739087742523442 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.739087742523442 to 16,8.72474018388996 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.72474018388996 to 18,9.710392625256477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.710392625256477 to 20,10.696045066622993 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.696045066622993 to 22,11.68169750798951 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.68169750798951 to 24,12.667349949356028 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.667349949356028 to 30,15.625374785363624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.625374785363624 to 32,16.650312742548252 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.650312742548252 to 34,17.67640191228825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.67640191228825 to 36,18.70249108202824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.70249108202824 to 38,19.728580251768232 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.728580251768232 to 40,20.760250987637164 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.760250987637164 to 42,21.878578199449233 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.878578199449233 to 44,23.128056652031393 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.128056652031393 to 46,24.53941169372583 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.53941169372583 to 48,26.158230620700653 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.158230620700653 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.6666666666666665 to 2,3.939354046530913 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.939354046530913 to 4,5.001730052446663 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.001730052446663 to 6,6.064106058362414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.064106058362414 to 8,7.126482064278165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.126482064278165 to 10,8.188858070193916 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.188858070193916 to 12,9.251234076109666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.251234076109666 to 14,10.313610082025416 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.313610082025416 to 16,11.375986087941167 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.375986087941167 to 18,12.438362093856917 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.438362093856917 to 20,13.500738099772667 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.500738099772667 to 22,14.563114105688417 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.563114105688417 to 24,15.625374785363341 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.625374785363341 to 30,18.718133731027244 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.718133731027244 to 32,19.749016249498496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.749016249498496 to 34,20.77989876796975 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.77989876796975 to 36,21.810781286441003 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.810781286441003 to 38,22.841663804912255 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.841663804912255 to 40,23.87254632338351 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.87254632338351 to 42,24.903428841854762 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.903428841854762 to 44,25.982696569652752 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.982696569652752 to 46,27.251511493540253 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.251511493540253 to 48,28.787528597885444 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.787528597885444 to 48.531,29.392405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8136659220705935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8136659220705935 to 6,3.80616056521638 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.80616056521638 to 8,4.798655208362167 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.798655208362167 to 10,5.791149851507954 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.791149851507954 to 12,6.783644494653741 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.783644494653741 to 14,7.776139137799528 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.776139137799528 to 16,8.768633780945315 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.768633780945315 to 18,9.761128424091101 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.761128424091101 to 20,10.753623067236886 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.753623067236886 to 22,11.746117710382672 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.746117710382672 to 24,12.738612353528458 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.738612353528458 to 30,15.716493891544781 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.716493891544781 to 32,16.733037996533994 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.733037996533994 to 34,17.74999831405548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.74999831405548 to 36,18.766958631576962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.766958631576962 to 38,19.783918949098446 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.783918949098446 to 40,20.807214956289876 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.807214956289876 to 42,21.917776089765052 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.917776089765052 to 44,23.157823752150794 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.157823752150794 to 46,24.557365456902385 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.557365456902385 to 48,26.160725135465302 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.160725135465302 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.8333333333333335 to 2,4.101489957149671 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.101489957149671 to 4,5.157403243903153 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.157403243903153 to 6,6.213316530656638 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.213316530656638 to 8,7.269229817410121 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.269229817410121 to 10,8.325143104163605 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.325143104163605 to 12,9.381056390917088 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.381056390917088 to 14,10.436969677670572 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.436969677670572 to 16,11.492882964424057 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.492882964424057 to 18,12.54879625117754 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.54879625117754 to 20,13.604709537931024 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.604709537931024 to 22,14.660622824684507 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.660622824684507 to 24,15.716493891544799 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.716493891544799 to 30,18.826933895118646 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.826933895118646 to 32,19.86373344989248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.86373344989248 to 34,20.90053300466631 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.90053300466631 to 36,21.937332559440144 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.937332559440144 to 38,22.974132114213976 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.974132114213976 to 40,24.010931668987805 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.010931668987805 to 42,25.047731223761637 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.047731223761637 to 44,26.13208424124733 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.13208424124733 to 46,27.407123855920563 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.407123855920563 to 48,28.952039760231727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.952039760231727 to 48.531,29.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8136659220705935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8136659220705935 to 6,3.80616056521638 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.80616056521638 to 8,4.798655208362167 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.798655208362167 to 10,5.791149851507954 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.791149851507954 to 12,6.783644494653741 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.783644494653741 to 14,7.776139137799528 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.776139137799528 to 16,8.768633780945315 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.768633780945315 to 18,9.761128424091101 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.761128424091101 to 20,10.753623067236886 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.753623067236886 to 22,11.746117710382672 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.746117710382672 to 24,12.738612353528458 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.738612353528458 to 30,15.716493891544781 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.716493891544781 to 32,16.733037996533994 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.733037996533994 to 34,17.74999831405548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.74999831405548 to 36,18.766958631576962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.766958631576962 to 38,19.783918949098446 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.783918949098446 to 40,20.807214956289876 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.807214956289876 to 42,21.917776089765052 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.917776089765052 to 44,23.157823752150794 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.157823752150794 to 46,24.557365456902385 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.557365456902385 to 48,26.160725135465302 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.160725135465302 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.8333333333333335 to 2,4.101489957149671 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.101489957149671 to 4,5.157403243903153 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.157403243903153 to 6,6.213316530656638 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.213316530656638 to 8,7.269229817410121 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.269229817410121 to 10,8.325143104163605 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.325143104163605 to 12,9.381056390917088 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.381056390917088 to 14,10.436969677670572 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.436969677670572 to 16,11.492882964424057 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.492882964424057 to 18,12.54879625117754 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.54879625117754 to 20,13.604709537931024 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.604709537931024 to 22,14.660622824684507 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.660622824684507 to 24,15.716493891544799 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.716493891544799 to 30,18.826933895118646 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.826933895118646 to 32,19.86373344989248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.86373344989248 to 34,20.90053300466631 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.90053300466631 to 36,21.937332559440144 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.937332559440144 to 38,22.974132114213976 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.974132114213976 to 40,24.010931668987805 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.010931668987805 to 42,25.047731223761637 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.047731223761637 to 44,26.13208424124733 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.13208424124733 to 46,27.407123855920563 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.407123855920563 to 48,28.952039760231727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.952039760231727 to 48.531,29.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.815178873242156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.815178873242156 to 6,3.811076835628442 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.811076835628442 to 8,4.8069747980147275 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.8069747980147275 to 10,5.802872760401014 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.802872760401014 to 12,6.7987707227872995 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.7987707227872995 to 14,7.794668685173586 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.794668685173586 to 16,8.79056664755987 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.79056664755987 to 18,9.786464609946156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.786464609946156 to 20,10.78236257233244 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.78236257233244 to 22,11.778260534718726 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.778260534718726 to 24,12.774158497105011 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.774158497105011 to 30,15.762035097710555 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.762035097710555 to 32,16.774257851651118 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.774257851651118 to 34,17.78666905002059 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.78666905002059 to 36,18.79908024839006 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.79908024839006 to 38,19.811491446759533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.811491446759533 to 40,20.83062917882029 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.83062917882029 to 42,21.937302369542923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.937302369542923 to 44,23.172634817943806 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.172634817943806 to 46,24.566280607575422 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.566280607575422 to 48,26.161944592477276 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.161944592477276 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.9166666666666665 to 2,4.182570523575729 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.182570523575729 to 4,5.235250870211739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.235250870211739 to 6,6.287931216847749 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.287931216847749 to 8,7.340611563483759 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.340611563483759 to 10,8.39329191011977 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.39329191011977 to 12,9.445972256755779 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.445972256755779 to 14,10.498652603391788 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.498652603391788 to 16,11.551332950027797 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.551332950027797 to 18,12.604013296663807 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.604013296663807 to 20,13.656693643299816 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.656693643299816 to 22,14.709373989935825 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.709373989935825 to 24,15.762035097710559 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.762035097710559 to 30,18.881329591381697 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.881329591381697 to 32,19.92108810039991 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.92108810039991 to 34,20.960846609418127 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.960846609418127 to 36,22.000605118436344 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.000605118436344 to 38,23.04036362745456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.04036362745456 to 40,24.080122136472777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.080122136472777 to 42,25.119880645490994 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.119880645490994 to 44,26.206777046294704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.206777046294704 to 46,27.484923401416186 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.484923401416186 to 48,29.03428894830902 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.03428894830902 to 48.531,29.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.815178873242156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.815178873242156 to 6,3.811076835628442 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.811076835628442 to 8,4.8069747980147275 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.8069747980147275 to 10,5.802872760401014 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.802872760401014 to 12,6.7987707227872995 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.7987707227872995 to 14,7.794668685173586 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.794668685173586 to 16,8.79056664755987 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.79056664755987 to 18,9.786464609946156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.786464609946156 to 20,10.78236257233244 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.78236257233244 to 22,11.778260534718726 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.778260534718726 to 24,12.774158497105011 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.774158497105011 to 30,15.762035097710555 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.762035097710555 to 32,16.774257851651118 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.774257851651118 to 34,17.78666905002059 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.78666905002059 to 36,18.79908024839006 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.79908024839006 to 38,19.811491446759533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.811491446759533 to 40,20.83062917882029 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.83062917882029 to 42,21.937302369542923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.937302369542923 to 44,23.172634817943806 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.172634817943806 to 46,24.566280607575422 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.566280607575422 to 48,26.161944592477276 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.161944592477276 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.9166666666666665 to 2,4.182570523575729 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.182570523575729 to 4,5.235250870211739 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.235250870211739 to 6,6.287931216847749 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.287931216847749 to 8,7.340611563483759 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.340611563483759 to 10,8.39329191011977 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.39329191011977 to 12,9.445972256755779 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.445972256755779 to 14,10.498652603391788 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.498652603391788 to 16,11.551332950027797 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.551332950027797 to 18,12.604013296663807 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.604013296663807 to 20,13.656693643299816 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.656693643299816 to 22,14.709373989935825 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.709373989935825 to 24,15.762035097710559 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.762035097710559 to 30,18.881329591381697 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.881329591381697 to 32,19.92108810039991 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.92108810039991 to 34,20.960846609418127 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.960846609418127 to 36,22.000605118436344 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.000605118436344 to 38,23.04036362745456 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.04036362745456 to 40,24.080122136472777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.080122136472777 to 42,25.119880645490994 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.119880645490994 to 44,26.206777046294704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.206777046294704 to 46,27.484923401416186 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.484923401416186 to 48,29.03428894830902 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.03428894830902 to 48.531,29.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.816750995009666 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.816750995009666 to 6,3.816040114003811 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.816040114003811 to 8,4.815329232997955 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.815329232997955 to 10,5.8146183519921 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.8146183519921 to 12,6.813907470986245 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.813907470986245 to 14,7.8131965899803895 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.8131965899803895 to 16,8.812485708974533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.812485708974533 to 18,9.81177482796868 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.81177482796868 to 20,10.811063946962825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.811063946962825 to 22,11.81035306595697 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.81035306595697 to 24,12.809642184951116 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.809642184951116 to 30,15.80755933641939 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.80755933641939 to 32,16.815381142822744 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.815381142822744 to 34,17.82325355004413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.82325355004413 to 36,18.831125957265513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.831125957265513 to 38,19.838998364486898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.838998364486898 to 40,20.85399701280143 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.85399701280143 to 42,21.956779256621797 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.956779256621797 to 44,23.18739692114284 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.18739692114284 to 46,24.575154298505343 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.575154298505343 to 48,26.163145459793295 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.163145459793295 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3 to 2,4.263659375657192 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.263659375657192 to 4,5.313105299365293 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.313105299365293 to 6,6.362551223073394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.362551223073394 to 8,7.411997146781496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.411997146781496 to 10,8.461443070489597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.461443070489597 to 12,9.510888994197698 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.510888994197698 to 14,10.5603349179058 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.5603349179058 to 16,11.609780841613903 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.609780841613903 to 18,12.659226765322005 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.659226765322005 to 20,13.708672689030106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.708672689030106 to 22,14.758118612738208 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.758118612738208 to 24,15.807559336419406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.807559336419406 to 30,18.9357188501791 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.9357188501791 to 32,19.978436967572225 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.978436967572225 to 34,21.02115508496535 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.02115508496535 to 36,22.063873202358476 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.063873202358476 to 38,23.1065913197516 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.1065913197516 to 40,24.149309437144726 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.149309437144726 to 42,25.19202755453785 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.19202755453785 to 44,26.281468174167873 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.281468174167873 to 46,27.562717893160844 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.562717893160844 to 48,29.11653376579971 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.11653376579971 to 48.531,29.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.816750995009666 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.816750995009666 to 6,3.816040114003811 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.816040114003811 to 8,4.815329232997955 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.815329232997955 to 10,5.8146183519921 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.8146183519921 to 12,6.813907470986245 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.813907470986245 to 14,7.8131965899803895 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.8131965899803895 to 16,8.812485708974533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.812485708974533 to 18,9.81177482796868 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.81177482796868 to 20,10.811063946962825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.811063946962825 to 22,11.81035306595697 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.81035306595697 to 24,12.809642184951116 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.809642184951116 to 30,15.80755933641939 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.80755933641939 to 32,16.815381142822744 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.815381142822744 to 34,17.82325355004413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.82325355004413 to 36,18.831125957265513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.831125957265513 to 38,19.838998364486898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.838998364486898 to 40,20.85399701280143 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.85399701280143 to 42,21.956779256621797 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.956779256621797 to 44,23.18739692114284 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.18739692114284 to 46,24.575154298505343 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.575154298505343 to 48,26.163145459793295 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.163145459793295 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3 to 2,4.263659375657192 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.263659375657192 to 4,5.313105299365293 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.313105299365293 to 6,6.362551223073394 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.362551223073394 to 8,7.411997146781496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.411997146781496 to 10,8.461443070489597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.461443070489597 to 12,9.510888994197698 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.510888994197698 to 14,10.5603349179058 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.5603349179058 to 16,11.609780841613903 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.609780841613903 to 18,12.659226765322005 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.659226765322005 to 20,13.708672689030106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.708672689030106 to 22,14.758118612738208 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.758118612738208 to 24,15.807559336419406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.807559336419406 to 30,18.9357188501791 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.9357188501791 to 32,19.978436967572225 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.978436967572225 to 34,21.02115508496535 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.02115508496535 to 36,22.063873202358476 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.063873202358476 to 38,23.1065913197516 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.1065913197516 to 40,24.149309437144726 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.149309437144726 to 42,25.19202755453785 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.19202755453785 to 44,26.281468174167873 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.281468174167873 to 46,27.562717893160844 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.562717893160844 to 48,29.11653376579971 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.11653376579971 to 48.531,29.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818380317285174 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818380317285174 to 6,3.821048161758135 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821048161758135 to 8,4.823716006231096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.823716006231096 to 10,5.826383850704057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.826383850704057 to 12,6.829051695177018 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.829051695177018 to 14,7.8317195396499795 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.8317195396499795 to 16,8.834387384122941 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.834387384122941 to 18,9.837055228595903 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.837055228595903 to 20,10.839723073068862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.839723073068862 to 22,11.842390917541824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.842390917541824 to 24,12.845058762014785 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.845058762014785 to 30,15.853062607213976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.853062607213976 to 32,16.85640638144624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.85640638144624 to 34,17.85975046785391 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.85975046785391 to 36,18.863094554261576 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.863094554261576 to 38,19.86643864066924 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86643864066924 to 40,20.877317293413533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.877317293413533 to 42,21.976205828971676 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.976205828971676 to 44,23.20210942406856 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.20210942406856 to 46,24.583986206268758 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.583986206268758 to 48,26.164327683125215 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164327683125215 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.0833333333333335 to 2,4.344756403355674 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.344756403355674 to 4,5.3909660611879 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.3909660611879 to 6,6.437175719020127 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.437175719020127 to 8,7.483385376852353 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.483385376852353 to 10,8.52959503468458 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.52959503468458 to 12,9.575804692516806 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.575804692516806 to 14,10.622014350349032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.622014350349032 to 16,11.668224008181259 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.668224008181259 to 18,12.714433666013486 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.714433666013486 to 20,13.760643323845711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.760643323845711 to 22,14.806852981677938 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.806852981677938 to 24,15.853062607213982 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.853062607213982 to 30,18.99009869991169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.99009869991169 to 32,20.035777386718504 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.035777386718504 to 34,21.081456073525317 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.081456073525317 to 36,22.127134760332126 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.127134760332126 to 38,23.17281344713894 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.17281344713894 to 40,24.21849213394575 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.21849213394575 to 42,25.264170820752565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.264170820752565 to 44,26.356156781894764 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.356156781894764 to 46,27.640506792386216 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.640506792386216 to 48,29.198774116471988 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.198774116471988 to 48.531,29.809072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818380317285174 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818380317285174 to 6,3.821048161758135 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821048161758135 to 8,4.823716006231096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.823716006231096 to 10,5.826383850704057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.826383850704057 to 12,6.829051695177018 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.829051695177018 to 14,7.8317195396499795 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.8317195396499795 to 16,8.834387384122941 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.834387384122941 to 18,9.837055228595903 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.837055228595903 to 20,10.839723073068862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.839723073068862 to 22,11.842390917541824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.842390917541824 to 24,12.845058762014785 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.845058762014785 to 30,15.853062607213976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.853062607213976 to 32,16.85640638144624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.85640638144624 to 34,17.85975046785391 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.85975046785391 to 36,18.863094554261576 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.863094554261576 to 38,19.86643864066924 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86643864066924 to 40,20.877317293413533 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.877317293413533 to 42,21.976205828971676 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.976205828971676 to 44,23.20210942406856 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.20210942406856 to 46,24.583986206268758 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.583986206268758 to 48,26.164327683125215 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164327683125215 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.0833333333333335 to 2,4.344756403355674 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.344756403355674 to 4,5.3909660611879 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.3909660611879 to 6,6.437175719020127 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.437175719020127 to 8,7.483385376852353 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.483385376852353 to 10,8.52959503468458 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.52959503468458 to 12,9.575804692516806 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.575804692516806 to 14,10.622014350349032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.622014350349032 to 16,11.668224008181259 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.668224008181259 to 18,12.714433666013486 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.714433666013486 to 20,13.760643323845711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.760643323845711 to 22,14.806852981677938 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.806852981677938 to 24,15.853062607213982 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.853062607213982 to 30,18.99009869991169 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.99009869991169 to 32,20.035777386718504 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.035777386718504 to 34,21.081456073525317 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.081456073525317 to 36,22.127134760332126 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.127134760332126 to 38,23.17281344713894 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.17281344713894 to 40,24.21849213394575 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.21849213394575 to 42,25.264170820752565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.264170820752565 to 44,26.356156781894764 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.356156781894764 to 46,27.640506792386216 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.640506792386216 to 48,29.198774116471988 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.198774116471988 to 48.531,29.809072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1 to 2,4.361231885504049 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.361231885504049 to 4,5.407164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.407164228412714 to 6,6.453096571321381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.453096571321381 to 8,7.499028914230047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.499028914230047 to 10,8.544961257138713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.544961257138713 to 12,9.590893600047378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.590893600047378 to 14,10.636825942956046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.636825942956046 to 16,11.682758285864711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.682758285864711 to 18,12.728690628773377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.728690628773377 to 20,13.774622971682044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.774622971682044 to 22,14.82055531459071 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.82055531459071 to 24,15.866487657499375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.866487657499375 to 30,19.004284686225375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.004284686225375 to 32,20.05021702913404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.05021702913404 to 34,21.096149372042703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.096149372042703 to 36,22.14208171495137 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.14208171495137 to 38,23.188014057860034 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.188014057860034 to 40,24.233946400768698 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.233946400768698 to 42,25.279878743677365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.279878743677365 to 44,26.372082799507414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.372082799507414 to 46,27.65669824697644 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.65669824697644 to 48,29.21534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.21534694771093 to 48.531,29.825738826862388 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1 to 2,4.361231885504049 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.361231885504049 to 4,5.407164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.407164228412714 to 6,6.453096571321381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.453096571321381 to 8,7.499028914230047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.499028914230047 to 10,8.544961257138713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.544961257138713 to 12,9.590893600047378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.590893600047378 to 14,10.636825942956046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.636825942956046 to 16,11.682758285864711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.682758285864711 to 18,12.728690628773377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.728690628773377 to 20,13.774622971682044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.774622971682044 to 22,14.82055531459071 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.82055531459071 to 24,15.866487657499375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.866487657499375 to 30,19.004284686225375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.004284686225375 to 32,20.05021702913404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.05021702913404 to 34,21.096149372042703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.096149372042703 to 36,22.14208171495137 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.14208171495137 to 38,23.188014057860034 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.188014057860034 to 40,24.233946400768698 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.233946400768698 to 42,25.279878743677365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.279878743677365 to 44,26.372082799507414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.372082799507414 to 46,27.65669824697644 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.65669824697644 to 48,29.21534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.21534694771093 to 48.531,29.825738826862388 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1666666666666665 to 2,4.427898552170715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.427898552170715 to 4,5.473830895079382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.473830895079382 to 6,6.519763237988047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.519763237988047 to 8,7.565695580896714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.565695580896714 to 10,8.61162792380538 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.61162792380538 to 12,9.657560266714047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.657560266714047 to 14,10.703492609622712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.703492609622712 to 16,11.749424952531378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.749424952531378 to 18,12.795357295440045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.795357295440045 to 20,13.84128963834871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.84128963834871 to 22,14.887221981257376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.887221981257376 to 24,15.933154324166043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.933154324166043 to 30,19.070951352892042 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.070951352892042 to 32,20.116883695800706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.116883695800706 to 34,21.16281603870937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.16281603870937 to 36,22.208748381618037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.208748381618037 to 38,23.2546807245267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.2546807245267 to 40,24.300613067435368 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.300613067435368 to 42,25.34654541034403 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.34654541034403 to 44,26.43874946617408 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.43874946617408 to 46,27.723364913643106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.723364913643106 to 48,29.282013614377597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.282013614377597 to 48.531,29.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1666666666666665 to 2,4.427898552170715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.427898552170715 to 4,5.473830895079382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.473830895079382 to 6,6.519763237988047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.519763237988047 to 8,7.565695580896714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.565695580896714 to 10,8.61162792380538 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.61162792380538 to 12,9.657560266714047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.657560266714047 to 14,10.703492609622712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.703492609622712 to 16,11.749424952531378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.749424952531378 to 18,12.795357295440045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.795357295440045 to 20,13.84128963834871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.84128963834871 to 22,14.887221981257376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.887221981257376 to 24,15.933154324166043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.933154324166043 to 30,19.070951352892042 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.070951352892042 to 32,20.116883695800706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.116883695800706 to 34,21.16281603870937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.16281603870937 to 36,22.208748381618037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.208748381618037 to 38,23.2546807245267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.2546807245267 to 40,24.300613067435368 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.300613067435368 to 42,25.34654541034403 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.34654541034403 to 44,26.43874946617408 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.43874946617408 to 46,27.723364913643106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.723364913643106 to 48,29.282013614377597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.282013614377597 to 48.531,29.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.3333333333333335 to 2,4.594565218837382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.594565218837382 to 4,5.640497561746048 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.640497561746048 to 6,6.686429904654714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.686429904654714 to 8,7.732362247563381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.732362247563381 to 10,8.778294590472047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.778294590472047 to 12,9.824226933380713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.824226933380713 to 14,10.870159276289378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.870159276289378 to 16,11.916091619198045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.916091619198045 to 18,12.962023962106711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.962023962106711 to 20,14.007956305015377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.007956305015377 to 22,15.053888647924044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.053888647924044 to 24,16.099820990832708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.099820990832708 to 30,19.237618019558706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.237618019558706 to 32,20.283550362467373 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.283550362467373 to 34,21.329482705376037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.329482705376037 to 36,22.375415048284705 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.375415048284705 to 38,23.42134739119337 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.42134739119337 to 40,24.467279734102032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.467279734102032 to 42,25.513212077010696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.513212077010696 to 44,26.605416132840745 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.605416132840745 to 46,27.890031580309774 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.890031580309774 to 48,29.448680281044265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.448680281044265 to 48.531,30.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.3333333333333335 to 2,4.594565218837382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.594565218837382 to 4,5.640497561746048 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.640497561746048 to 6,6.686429904654714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.686429904654714 to 8,7.732362247563381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.732362247563381 to 10,8.778294590472047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.778294590472047 to 12,9.824226933380713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.824226933380713 to 14,10.870159276289378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.870159276289378 to 16,11.916091619198045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.916091619198045 to 18,12.962023962106711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.962023962106711 to 20,14.007956305015377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.007956305015377 to 22,15.053888647924044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.053888647924044 to 24,16.099820990832708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.099820990832708 to 30,19.237618019558706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.237618019558706 to 32,20.283550362467373 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.283550362467373 to 34,21.329482705376037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.329482705376037 to 36,22.375415048284705 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.375415048284705 to 38,23.42134739119337 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.42134739119337 to 40,24.467279734102032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.467279734102032 to 42,25.513212077010696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.513212077010696 to 44,26.605416132840745 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.605416132840745 to 46,27.890031580309774 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.890031580309774 to 48,29.448680281044265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.448680281044265 to 48.531,30.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,4 to 2,5.261231885504047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,5.261231885504047 to 4,6.307164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,6.307164228412714 to 6,7.353096571321379 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,7.353096571321379 to 8,8.399028914230046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,8.399028914230046 to 10,9.444961257138711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,9.444961257138711 to 12,10.490893600047377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,10.490893600047377 to 14,11.536825942956044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,11.536825942956044 to 16,12.58275828586471 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,12.58275828586471 to 18,13.628690628773375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,13.628690628773375 to 20,14.674622971682043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.674622971682043 to 22,15.720555314590708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.720555314590708 to 24,16.766487657499376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.766487657499376 to 30,19.904284686225374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.904284686225374 to 32,20.950217029134038 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.950217029134038 to 34,21.9961493720427 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.9961493720427 to 36,23.042081714951372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,23.042081714951372 to 38,24.088014057860036 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,24.088014057860036 to 40,25.1339464007687 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,25.1339464007687 to 42,26.179878743677364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,26.179878743677364 to 44,27.272082799507412 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,27.272082799507412 to 46,28.556698246976442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,28.556698246976442 to 48,30.11534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,30.11534694771093 to 48.531,30.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,4 to 2,5.261231885504047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,5.261231885504047 to 4,6.307164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,6.307164228412714 to 6,7.353096571321379 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,7.353096571321379 to 8,8.399028914230046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,8.399028914230046 to 10,9.444961257138711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,9.444961257138711 to 12,10.490893600047377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,10.490893600047377 to 14,11.536825942956044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,11.536825942956044 to 16,12.58275828586471 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,12.58275828586471 to 18,13.628690628773375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,13.628690628773375 to 20,14.674622971682043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.674622971682043 to 22,15.720555314590708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.720555314590708 to 24,16.766487657499376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.766487657499376 to 30,19.904284686225374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.904284686225374 to 32,20.950217029134038 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.950217029134038 to 34,21.9961493720427 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.9961493720427 to 36,23.042081714951372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,23.042081714951372 to 38,24.088014057860036 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,24.088014057860036 to 40,25.1339464007687 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,25.1339464007687 to 42,26.179878743677364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,26.179878743677364 to 44,27.272082799507412 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,27.272082799507412 to 46,28.556698246976442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,28.556698246976442 to 48,30.11534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,30.11534694771093 to 48.531,30.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

