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
set object 13 rectangle from 24,12.308827308855605 to 30,15.170052665022194 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.170052665022194 to 32,16.23128551400913 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.23128551400913 to 34,17.30360268144846 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.30360268144846 to 36,18.37591984888779 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.37591984888779 to 38,19.44823701632712 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.44823701632712 to 40,20.522981762767945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.522981762767945 to 42,21.679888845617604 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.679888845617604 to 44,22.976464045070944 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.976464045070944 to 46,24.447244451080653 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.447244451080653 to 48,26.144658863505796 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.144658863505796 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8333333333333333 to 2,3.129213127057589 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.129213127057589 to 4,4.223930461282157 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.223930461282157 to 6,5.318647795506725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.318647795506725 to 8,6.413365129731293 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.413365129731293 to 10,7.508082463955861 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.508082463955861 to 12,8.60279979818043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.60279979818043 to 14,9.697517132404998 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.697517132404998 to 16,10.792234466629566 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.792234466629566 to 18,11.886951800854133 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.886951800854133 to 20,12.981669135078702 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.981669135078702 to 22,14.07638646930327 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.07638646930327 to 24,15.170052665022203 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.170052665022203 to 30,18.174711462342927 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.174711462342927 to 32,19.175948302685686 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.175948302685686 to 34,20.177185143028446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.177185143028446 to 36,21.178421983371205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.178421983371205 to 38,22.179658823713964 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.179658823713964 to 40,23.180895664056724 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.180895664056724 to 42,24.182132504399483 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.182132504399483 to 44,25.235930444969565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.235930444969565 to 46,26.473318689959193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.473318689959193 to 48,27.964739076708515 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.964739076708515 to 48.531,28.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 13 rectangle from 24,12.308827308855605 to 30,15.170052665022194 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.170052665022194 to 32,16.23128551400913 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.23128551400913 to 34,17.30360268144846 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.30360268144846 to 36,18.37591984888779 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.37591984888779 to 38,19.44823701632712 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.44823701632712 to 40,20.522981762767945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.522981762767945 to 42,21.679888845617604 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.679888845617604 to 44,22.976464045070944 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.976464045070944 to 46,24.447244451080653 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.447244451080653 to 48,26.144658863505796 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.144658863505796 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8333333333333333 to 2,3.129213127057589 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.129213127057589 to 4,4.223930461282157 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.223930461282157 to 6,5.318647795506725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.318647795506725 to 8,6.413365129731293 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.413365129731293 to 10,7.508082463955861 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.508082463955861 to 12,8.60279979818043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.60279979818043 to 14,9.697517132404998 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.697517132404998 to 16,10.792234466629566 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.792234466629566 to 18,11.886951800854133 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.886951800854133 to 20,12.981669135078702 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.981669135078702 to 22,14.07638646930327 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.07638646930327 to 24,15.170052665022203 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.170052665022203 to 30,18.174711462342927 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.174711462342927 to 32,19.175948302685686 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.175948302685686 to 34,20.177185143028446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.177185143028446 to 36,21.178421983371205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.178421983371205 to 38,22.179658823713964 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.179658823713964 to 40,23.180895664056724 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.180895664056724 to 42,24.182132504399483 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.182132504399483 to 44,25.235930444969565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.235930444969565 to 46,26.473318689959193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.473318689959193 to 48,27.964739076708515 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.964739076708515 to 48.531,28.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 3 rectangle from 4,2.80152937542664 to 6,3.755853224041053 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.755853224041053 to 8,4.710177072655466 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.710177072655466 to 10,5.664500921269879 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.664500921269879 to 12,6.618824769884293 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.618824769884293 to 14,7.573148618498706 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.573148618498706 to 16,8.52747246711312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.52747246711312 to 18,9.481796315727532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.481796315727532 to 20,10.436120164341945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.436120164341945 to 22,11.390444012956356 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.390444012956356 to 24,12.34476786157077 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.34476786157077 to 30,15.215498411999413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.215498411999413 to 32,16.27357380179343 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.27357380179343 to 34,17.341226185470667 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.341226185470667 to 36,18.408878569147905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.408878569147905 to 38,19.476530952825144 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.476530952825144 to 40,20.546875841171133 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.546875841171133 to 42,21.69994709922948 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.69994709922948 to 44,22.991820955288976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.991820955288976 to 46,24.456636463369726 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.456636463369726 to 48,26.146097630959886 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.146097630959886 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.9166666666666667 to 2,3.2101842449013893 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2101842449013893 to 4,4.301659410417287 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.301659410417287 to 6,5.393134575933185 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.393134575933185 to 8,6.4846097414490815 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.4846097414490815 to 10,7.576084906964979 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.576084906964979 to 12,8.667560072480876 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.667560072480876 to 14,9.759035237996773 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.759035237996773 to 16,10.850510403512668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.850510403512668 to 18,11.941985569028565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.941985569028565 to 20,13.033460734544462 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.033460734544462 to 22,14.12493590006036 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.12493590006036 to 24,15.215498411999402 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.215498411999402 to 30,18.228960643198835 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.228960643198835 to 32,19.233171722088727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.233171722088727 to 34,20.237382800978615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.237382800978615 to 36,21.241593879868507 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.241593879868507 to 38,22.2458049587584 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.2458049587584 to 40,23.250016037648287 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.250016037648287 to 42,24.25422711653818 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.25422711653818 to 44,25.310580067763432 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.310580067763432 to 46,26.55113901164405 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.55113901164405 to 48,28.047034193323636 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.047034193323636 to 48.531,28.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 3 rectangle from 4,2.80152937542664 to 6,3.755853224041053 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.755853224041053 to 8,4.710177072655466 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.710177072655466 to 10,5.664500921269879 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.664500921269879 to 12,6.618824769884293 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.618824769884293 to 14,7.573148618498706 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.573148618498706 to 16,8.52747246711312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.52747246711312 to 18,9.481796315727532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.481796315727532 to 20,10.436120164341945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.436120164341945 to 22,11.390444012956356 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.390444012956356 to 24,12.34476786157077 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.34476786157077 to 30,15.215498411999413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.215498411999413 to 32,16.27357380179343 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.27357380179343 to 34,17.341226185470667 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.341226185470667 to 36,18.408878569147905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.408878569147905 to 38,19.476530952825144 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.476530952825144 to 40,20.546875841171133 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.546875841171133 to 42,21.69994709922948 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.69994709922948 to 44,22.991820955288976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.991820955288976 to 46,24.456636463369726 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.456636463369726 to 48,26.146097630959886 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.146097630959886 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.9166666666666667 to 2,3.2101842449013893 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2101842449013893 to 4,4.301659410417287 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.301659410417287 to 6,5.393134575933185 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.393134575933185 to 8,6.4846097414490815 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.4846097414490815 to 10,7.576084906964979 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.576084906964979 to 12,8.667560072480876 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.667560072480876 to 14,9.759035237996773 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.759035237996773 to 16,10.850510403512668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.850510403512668 to 18,11.941985569028565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.941985569028565 to 20,13.033460734544462 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.033460734544462 to 22,14.12493590006036 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.12493590006036 to 24,15.215498411999402 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.215498411999402 to 30,18.228960643198835 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.228960643198835 to 32,19.233171722088727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.233171722088727 to 34,20.237382800978615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.237382800978615 to 36,21.241593879868507 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.241593879868507 to 38,22.2458049587584 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.2458049587584 to 40,23.250016037648287 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.250016037648287 to 42,24.25422711653818 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.25422711653818 to 44,25.310580067763432 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.310580067763432 to 46,26.55113901164405 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.55113901164405 to 48,28.047034193323636 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.047034193323636 to 48.531,28.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 3 rectangle from 4,2.8022503551228852 to 6,3.760095492978348 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.760095492978348 to 8,4.7179406308338105 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7179406308338105 to 10,5.675785768689274 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.675785768689274 to 12,6.633630906544737 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.633630906544737 to 14,7.5914760444002 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.5914760444002 to 16,8.549321182255662 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.549321182255662 to 18,9.507166320111127 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.507166320111127 to 20,10.46501145796659 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.46501145796659 to 22,11.422856595822052 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.422856595822052 to 24,12.380701733677515 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.380701733677515 to 30,15.260974507273565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.260974507273565 to 32,16.31577971491962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.31577971491962 to 34,17.378776336910946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.378776336910946 to 36,18.441772958902273 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.441772958902273 to 38,19.504769580893598 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.504769580893598 to 40,20.570735543423382 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.570735543423382 to 42,21.719965501312945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.719965501312945 to 44,23.007135496893923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.007135496893923 to 46,24.46599031748584 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.46599031748584 to 48,26.14751841390359 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14751841390359 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2 to 2,3.2911653949184787 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2911653949184787 to 4,4.379401182335442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.379401182335442 to 6,5.467636969752406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.467636969752406 to 8,6.55587275716937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.55587275716937 to 10,7.6441085445863335 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.6441085445863335 to 12,8.732344332003297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.732344332003297 to 14,9.820580119420262 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.820580119420262 to 16,10.908815906837225 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.908815906837225 to 18,11.99705169425419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.99705169425419 to 20,13.085287481671152 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.085287481671152 to 22,14.173523269088117 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.173523269088117 to 24,15.260974507273556 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.260974507273556 to 30,18.283238921421106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.283238921421106 to 32,19.290421219292753 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.290421219292753 to 34,20.297603517164404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.297603517164404 to 36,21.304785815036055 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.304785815036055 to 38,22.311968112907707 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.311968112907707 to 40,23.319150410779354 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.319150410779354 to 42,24.326332708651005 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.326332708651005 to 44,25.385238078060215 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.385238078060215 to 46,26.628960583209622 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.628960583209622 to 48,28.129325938399372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.129325938399372 to 48.531,28.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 3 rectangle from 4,2.8022503551228852 to 6,3.760095492978348 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.760095492978348 to 8,4.7179406308338105 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7179406308338105 to 10,5.675785768689274 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.675785768689274 to 12,6.633630906544737 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.633630906544737 to 14,7.5914760444002 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.5914760444002 to 16,8.549321182255662 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.549321182255662 to 18,9.507166320111127 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.507166320111127 to 20,10.46501145796659 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.46501145796659 to 22,11.422856595822052 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.422856595822052 to 24,12.380701733677515 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.380701733677515 to 30,15.260974507273565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.260974507273565 to 32,16.31577971491962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.31577971491962 to 34,17.378776336910946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.378776336910946 to 36,18.441772958902273 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.441772958902273 to 38,19.504769580893598 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.504769580893598 to 40,20.570735543423382 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.570735543423382 to 42,21.719965501312945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.719965501312945 to 44,23.007135496893923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.007135496893923 to 46,24.46599031748584 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.46599031748584 to 48,26.14751841390359 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14751841390359 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2 to 2,3.2911653949184787 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2911653949184787 to 4,4.379401182335442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.379401182335442 to 6,5.467636969752406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.467636969752406 to 8,6.55587275716937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.55587275716937 to 10,7.6441085445863335 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.6441085445863335 to 12,8.732344332003297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.732344332003297 to 14,9.820580119420262 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.820580119420262 to 16,10.908815906837225 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.908815906837225 to 18,11.99705169425419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.99705169425419 to 20,13.085287481671152 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.085287481671152 to 22,14.173523269088117 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.173523269088117 to 24,15.260974507273556 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.260974507273556 to 30,18.283238921421106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.283238921421106 to 32,19.290421219292753 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.290421219292753 to 34,20.297603517164404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.297603517164404 to 36,21.304785815036055 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.304785815036055 to 38,22.311968112907707 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.311968112907707 to 40,23.319150410779354 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.319150410779354 to 42,24.326332708651005 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.326332708651005 to 44,25.385238078060215 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.385238078060215 to 46,26.628960583209622 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.628960583209622 to 48,28.129325938399372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.129325938399372 to 48.531,28.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.803940461017546 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.803940461017546 to 6,3.7687993384777436 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7687993384777436 to 8,4.7336582159379414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7336582159379414 to 10,5.69851709339814 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.69851709339814 to 12,6.663375970858338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.663375970858338 to 14,7.628234848318536 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.628234848318536 to 16,8.593093725778735 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.593093725778735 to 18,9.557952603238933 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.557952603238933 to 20,10.522811480699131 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.522811480699131 to 22,11.487670358159331 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.487670358159331 to 24,12.45252923561953 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.45252923561953 to 30,15.352000085521725 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.352000085521725 to 32,16.3999388335877 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.3999388335877 to 34,17.453651529244894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.453651529244894 to 36,18.507364224902084 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.507364224902084 to 38,19.56107692055928 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.56107692055928 to 40,20.61834730560298 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.61834730560298 to 42,21.759879111354255 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.759879111354255 to 44,23.037634898442203 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.037634898442203 to 46,24.48458220451216 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.48458220451216 to 48,26.150305780446036 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.150305780446036 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.1666666666666665 to 2,3.4531569763302032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.4531569763302032 to 4,4.534920788383238 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.534920788383238 to 6,5.616684600436274 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.616684600436274 to 8,6.69844841248931 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.69844841248931 to 10,7.780212224542345 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.780212224542345 to 12,8.861976036595381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.861976036595381 to 14,9.943739848648416 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.943739848648416 to 16,11.025503660701451 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.025503660701451 to 18,12.107267472754488 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.107267472754488 to 20,13.189031284807523 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.189031284807523 to 22,14.270795096860558 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.270795096860558 to 24,15.35200008554832 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.35200008554832 to 30,18.391869377029757 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.391869377029757 to 32,19.40498643830568 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.40498643830568 to 34,20.418103499581605 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.418103499581605 to 36,21.431220560857525 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.431220560857525 to 38,22.44433762213345 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.44433762213345 to 40,23.457454683409374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.457454683409374 to 42,24.470571744685298 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.470571744685298 to 44,25.534575451722272 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.534575451722272 to 46,26.784605122049452 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.784605122049452 to 48,28.293898968941733 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.293898968941733 to 48.531,28.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.803940461017546 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.803940461017546 to 6,3.7687993384777436 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7687993384777436 to 8,4.7336582159379414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7336582159379414 to 10,5.69851709339814 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.69851709339814 to 12,6.663375970858338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.663375970858338 to 14,7.628234848318536 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.628234848318536 to 16,8.593093725778735 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.593093725778735 to 18,9.557952603238933 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.557952603238933 to 20,10.522811480699131 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.522811480699131 to 22,11.487670358159331 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.487670358159331 to 24,12.45252923561953 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.45252923561953 to 30,15.352000085521725 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.352000085521725 to 32,16.3999388335877 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.3999388335877 to 34,17.453651529244894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.453651529244894 to 36,18.507364224902084 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.507364224902084 to 38,19.56107692055928 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.56107692055928 to 40,20.61834730560298 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.61834730560298 to 42,21.759879111354255 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.759879111354255 to 44,23.037634898442203 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.037634898442203 to 46,24.48458220451216 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.48458220451216 to 48,26.150305780446036 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.150305780446036 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.1666666666666665 to 2,3.4531569763302032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.4531569763302032 to 4,4.534920788383238 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.534920788383238 to 6,5.616684600436274 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.616684600436274 to 8,6.69844841248931 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.69844841248931 to 10,7.780212224542345 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.780212224542345 to 12,8.861976036595381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.861976036595381 to 14,9.943739848648416 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.943739848648416 to 16,11.025503660701451 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.025503660701451 to 18,12.107267472754488 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.107267472754488 to 20,13.189031284807523 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.189031284807523 to 22,14.270795096860558 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.270795096860558 to 24,15.35200008554832 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.35200008554832 to 30,18.391869377029757 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.391869377029757 to 32,19.40498643830568 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.40498643830568 to 34,20.418103499581605 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.418103499581605 to 36,21.431220560857525 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.431220560857525 to 38,22.44433762213345 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.44433762213345 to 40,23.457454683409374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.457454683409374 to 42,24.470571744685298 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.470571744685298 to 44,25.534575451722272 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.534575451722272 to 46,26.784605122049452 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.784605122049452 to 48,28.293898968941733 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.293898968941733 to 48.531,28.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.805945317686202 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.805945317686202 to 6,3.777777951422925 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.777777951422925 to 8,4.7496105851596475 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7496105851596475 to 10,5.72144321889637 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.72144321889637 to 12,6.693275852633093 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.693275852633093 to 14,7.665108486369816 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.665108486369816 to 16,8.636941120106538 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.636941120106538 to 18,9.608773753843261 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.608773753843261 to 20,10.580606387579985 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.580606387579985 to 22,11.552439021316708 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.552439021316708 to 24,12.524271655053433 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.524271655053433 to 30,15.443096844320875 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.443096844320875 to 32,16.483753816932673 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.483753816932673 to 34,17.528220033021373 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.528220033021373 to 36,18.57268624911007 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.57268624911007 to 38,19.61715246519877 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.61715246519877 to 40,20.665809227478135 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.665809227478135 to 42,21.79962342363061 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.79962342363061 to 44,23.067957896731333 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.067957896731333 to 46,24.503017914222827 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.503017914222827 to 48,26.15302054960268 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15302054960268 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.3333333333333335 to 2,3.6151864653343164 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.6151864653343164 to 4,4.690484930911871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.690484930911871 to 6,5.765783396489426 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.765783396489426 to 8,6.841081862066981 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.841081862066981 to 10,7.916380327644536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.916380327644536 to 12,8.991678793222091 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.991678793222091 to 14,10.066977258799646 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.066977258799646 to 16,11.142275724377201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.142275724377201 to 18,12.217574189954755 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.217574189954755 to 20,13.29287265553231 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.29287265553231 to 22,14.368171121109865 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.368171121109865 to 24,15.443096844325858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.443096844325858 to 30,18.500578207166665 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.500578207166665 to 32,19.519621883968124 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.519621883968124 to 34,20.538665560769584 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.538665560769584 to 36,21.55770923757104 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.55770923757104 to 38,22.5767529143725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.5767529143725 to 40,23.595796591173958 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.595796591173958 to 42,24.614840267975417 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.614840267975417 to 44,25.68393558794313 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.68393558794313 to 46,26.94024798753963 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.94024798753963 to 48,28.4584575334496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.4584575334496 to 48.531,29.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.805945317686202 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.805945317686202 to 6,3.777777951422925 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.777777951422925 to 8,4.7496105851596475 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7496105851596475 to 10,5.72144321889637 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.72144321889637 to 12,6.693275852633093 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.693275852633093 to 14,7.665108486369816 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.665108486369816 to 16,8.636941120106538 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.636941120106538 to 18,9.608773753843261 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.608773753843261 to 20,10.580606387579985 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.580606387579985 to 22,11.552439021316708 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.552439021316708 to 24,12.524271655053433 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.524271655053433 to 30,15.443096844320875 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.443096844320875 to 32,16.483753816932673 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.483753816932673 to 34,17.528220033021373 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.528220033021373 to 36,18.57268624911007 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.57268624911007 to 38,19.61715246519877 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.61715246519877 to 40,20.665809227478135 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.665809227478135 to 42,21.79962342363061 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.79962342363061 to 44,23.067957896731333 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.067957896731333 to 46,24.503017914222827 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.503017914222827 to 48,26.15302054960268 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15302054960268 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.3333333333333335 to 2,3.6151864653343164 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.6151864653343164 to 4,4.690484930911871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.690484930911871 to 6,5.765783396489426 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.765783396489426 to 8,6.841081862066981 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.841081862066981 to 10,7.916380327644536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.916380327644536 to 12,8.991678793222091 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.991678793222091 to 14,10.066977258799646 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.066977258799646 to 16,11.142275724377201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.142275724377201 to 18,12.217574189954755 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.217574189954755 to 20,13.29287265553231 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.29287265553231 to 22,14.368171121109865 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.368171121109865 to 24,15.443096844325858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.443096844325858 to 30,18.500578207166665 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.500578207166665 to 32,19.519621883968124 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.519621883968124 to 34,20.538665560769584 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.538665560769584 to 36,21.55770923757104 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.55770923757104 to 38,22.5767529143725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.5767529143725 to 40,23.595796591173958 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.595796591173958 to 42,24.614840267975417 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.614840267975417 to 44,25.68393558794313 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.68393558794313 to 46,26.94024798753963 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.94024798753963 to 48,28.4584575334496 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.4584575334496 to 48.531,29.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.808246292839592 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.808246292839592 to 6,3.7870107563217292 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7870107563217292 to 8,4.765775219803866 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.765775219803866 to 10,5.744539683286003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.744539683286003 to 12,6.7233041467681405 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.7233041467681405 to 14,7.702068610250278 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.702068610250278 to 16,8.680833073732414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.680833073732414 to 18,9.659597537214552 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.659597537214552 to 20,10.63836200069669 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.63836200069669 to 22,11.617126464178826 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.617126464178826 to 24,12.595890927660964 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.595890927660964 to 30,15.534232228233012 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.534232228233012 to 32,16.567214919395887 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.567214919395887 to 34,17.602473005619423 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.602473005619423 to 36,18.637731091842962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.637731091842962 to 38,19.672989178066494 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.672989178066494 to 40,20.71311311399546 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.71311311399546 to 42,21.83919189768175 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.83919189768175 to 44,23.09809993938728 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.09809993938728 to 46,24.521295139552894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.521295139552894 to 48,26.15566229676383 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15566229676383 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.5 to 2,3.777252542739217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.777252542739217 to 4,4.846089352861071 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.846089352861071 to 6,5.914926162982925 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.914926162982925 to 8,6.9837629731047794 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.9837629731047794 to 10,8.052599783226635 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.052599783226635 to 12,9.121436593348488 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.121436593348488 to 14,10.190273403470343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.190273403470343 to 16,11.259110213592198 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.259110213592198 to 18,12.327947023714051 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.327947023714051 to 20,13.396783833835906 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.396783833835906 to 22,14.46562064395776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.46562064395776 to 24,15.534232228225694 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.534232228225694 to 30,18.609340865818243 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.609340865818243 to 32,19.63430554768667 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.63430554768667 to 34,20.659270229555094 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.659270229555094 to 36,21.684234911423523 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.684234911423523 to 38,22.70919959329195 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.70919959329195 to 40,23.734164275160374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.734164275160374 to 42,24.7591289570288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.7591289570288 to 44,25.833311524489297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.833311524489297 to 46,27.095884842266468 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.095884842266468 to 48,28.623000965184296 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.623000965184296 to 48.531,29.225738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.808246292839592 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.808246292839592 to 6,3.7870107563217292 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7870107563217292 to 8,4.765775219803866 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.765775219803866 to 10,5.744539683286003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.744539683286003 to 12,6.7233041467681405 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.7233041467681405 to 14,7.702068610250278 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.702068610250278 to 16,8.680833073732414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.680833073732414 to 18,9.659597537214552 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.659597537214552 to 20,10.63836200069669 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.63836200069669 to 22,11.617126464178826 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.617126464178826 to 24,12.595890927660964 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.595890927660964 to 30,15.534232228233012 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.534232228233012 to 32,16.567214919395887 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.567214919395887 to 34,17.602473005619423 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.602473005619423 to 36,18.637731091842962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.637731091842962 to 38,19.672989178066494 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.672989178066494 to 40,20.71311311399546 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.71311311399546 to 42,21.83919189768175 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.83919189768175 to 44,23.09809993938728 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.09809993938728 to 46,24.521295139552894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.521295139552894 to 48,26.15566229676383 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15566229676383 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.5 to 2,3.777252542739217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.777252542739217 to 4,4.846089352861071 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.846089352861071 to 6,5.914926162982925 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.914926162982925 to 8,6.9837629731047794 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.9837629731047794 to 10,8.052599783226635 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.052599783226635 to 12,9.121436593348488 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.121436593348488 to 14,10.190273403470343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.190273403470343 to 16,11.259110213592198 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.259110213592198 to 18,12.327947023714051 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.327947023714051 to 20,13.396783833835906 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.396783833835906 to 22,14.46562064395776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.46562064395776 to 24,15.534232228225694 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.534232228225694 to 30,18.609340865818243 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.609340865818243 to 32,19.63430554768667 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.63430554768667 to 34,20.659270229555094 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.659270229555094 to 36,21.684234911423523 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.684234911423523 to 38,22.70919959329195 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.70919959329195 to 40,23.734164275160374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.734164275160374 to 42,24.7591289570288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.7591289570288 to 44,25.833311524489297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.833311524489297 to 46,27.095884842266468 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.095884842266468 to 48,28.623000965184296 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.623000965184296 to 48.531,29.225738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.810825535690862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.810825535690862 to 6,3.7964779770573784 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7964779770573784 to 8,4.782130418423895 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.782130418423895 to 10,5.767782859790413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.767782859790413 to 12,6.753435301156929 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.753435301156929 to 14,7.739087742523447 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.739087742523447 to 16,8.724740183889963 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.724740183889963 to 18,9.71039262525648 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.71039262525648 to 20,10.696045066622997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.696045066622997 to 22,11.681697507989515 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.681697507989515 to 24,12.667349949356032 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.667349949356032 to 30,15.62537478536363 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.62537478536363 to 32,16.650312742548255 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.650312742548255 to 34,17.67640191228825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.67640191228825 to 36,18.70249108202824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.70249108202824 to 38,19.72858025176823 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.72858025176823 to 40,20.76025098763716 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.76025098763716 to 42,21.878578199449226 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.878578199449226 to 44,23.128056652031383 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.128056652031383 to 46,24.53941169372582 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.53941169372582 to 48,26.15823062070064 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15823062070064 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.6666666666666665 to 2,3.9393540465309136 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.9393540465309136 to 4,5.001730052446664 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.001730052446664 to 6,6.064106058362415 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.064106058362415 to 8,7.126482064278166 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.126482064278166 to 10,8.188858070193918 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.188858070193918 to 12,9.25123407610967 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.25123407610967 to 14,10.313610082025418 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.313610082025418 to 16,11.375986087941168 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.375986087941168 to 18,12.438362093856918 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.438362093856918 to 20,13.500738099772668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.500738099772668 to 22,14.563114105688419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.563114105688419 to 24,15.625374785363343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.625374785363343 to 30,18.718133731027248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.718133731027248 to 32,19.7490162494985 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.7490162494985 to 34,20.779898767969755 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.779898767969755 to 36,21.810781286441006 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.810781286441006 to 38,22.841663804912262 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.841663804912262 to 40,23.872546323383514 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.872546323383514 to 42,24.903428841854765 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.903428841854765 to 44,25.982696569652756 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.982696569652756 to 46,27.25151149354026 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.25151149354026 to 48,28.78752859788545 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.78752859788545 to 48.531,29.392405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.810825535690862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.810825535690862 to 6,3.7964779770573784 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7964779770573784 to 8,4.782130418423895 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.782130418423895 to 10,5.767782859790413 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.767782859790413 to 12,6.753435301156929 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.753435301156929 to 14,7.739087742523447 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.739087742523447 to 16,8.724740183889963 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.724740183889963 to 18,9.71039262525648 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.71039262525648 to 20,10.696045066622997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.696045066622997 to 22,11.681697507989515 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.681697507989515 to 24,12.667349949356032 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.667349949356032 to 30,15.62537478536363 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.62537478536363 to 32,16.650312742548255 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.650312742548255 to 34,17.67640191228825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.67640191228825 to 36,18.70249108202824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.70249108202824 to 38,19.72858025176823 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.72858025176823 to 40,20.76025098763716 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.76025098763716 to 42,21.878578199449226 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.878578199449226 to 44,23.128056652031383 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.128056652031383 to 46,24.53941169372582 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.53941169372582 to 48,26.15823062070064 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15823062070064 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.6666666666666665 to 2,3.9393540465309136 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.9393540465309136 to 4,5.001730052446664 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.001730052446664 to 6,6.064106058362415 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.064106058362415 to 8,7.126482064278166 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.126482064278166 to 10,8.188858070193918 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.188858070193918 to 12,9.25123407610967 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.25123407610967 to 14,10.313610082025418 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.313610082025418 to 16,11.375986087941168 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.375986087941168 to 18,12.438362093856918 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.438362093856918 to 20,13.500738099772668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.500738099772668 to 22,14.563114105688419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.563114105688419 to 24,15.625374785363343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.625374785363343 to 30,18.718133731027248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.718133731027248 to 32,19.7490162494985 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.7490162494985 to 34,20.779898767969755 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.779898767969755 to 36,21.810781286441006 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.810781286441006 to 38,22.841663804912262 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.841663804912262 to 40,23.872546323383514 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.872546323383514 to 42,24.903428841854765 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.903428841854765 to 44,25.982696569652756 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.982696569652756 to 46,27.25151149354026 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.25151149354026 to 48,28.78752859788545 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.78752859788545 to 48.531,29.392405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 4 rectangle from 6,3.80616056521638 to 8,4.798655208362166 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.798655208362166 to 10,5.791149851507952 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.791149851507952 to 12,6.783644494653738 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.783644494653738 to 14,7.7761391377995235 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.7761391377995235 to 16,8.768633780945311 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.768633780945311 to 18,9.761128424091096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.761128424091096 to 20,10.753623067236882 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.753623067236882 to 22,11.746117710382668 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.746117710382668 to 24,12.738612353528454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.738612353528454 to 30,15.716493891544776 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.716493891544776 to 32,16.733037996533987 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.733037996533987 to 34,17.74999831405547 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.74999831405547 to 36,18.76695863157695 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.76695863157695 to 38,19.78391894909844 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.78391894909844 to 40,20.807214956289865 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.807214956289865 to 42,21.91777608976504 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.91777608976504 to 44,23.15782375215078 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.15782375215078 to 46,24.55736545690237 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.55736545690237 to 48,26.160725135465288 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.160725135465288 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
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
set object 36 rectangle from 24,15.716493891544799 to 30,18.82693389511865 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.82693389511865 to 32,19.863733449892482 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.863733449892482 to 34,20.900533004666315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.900533004666315 to 36,21.937332559440147 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.937332559440147 to 38,22.97413211421398 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.97413211421398 to 40,24.010931668987812 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.010931668987812 to 42,25.04773122376164 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.04773122376164 to 44,26.132084241247338 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.132084241247338 to 46,27.40712385592057 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.40712385592057 to 48,28.952039760231738 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.952039760231738 to 48.531,29.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 4 rectangle from 6,3.80616056521638 to 8,4.798655208362166 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.798655208362166 to 10,5.791149851507952 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.791149851507952 to 12,6.783644494653738 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.783644494653738 to 14,7.7761391377995235 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.7761391377995235 to 16,8.768633780945311 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.768633780945311 to 18,9.761128424091096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.761128424091096 to 20,10.753623067236882 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.753623067236882 to 22,11.746117710382668 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.746117710382668 to 24,12.738612353528454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.738612353528454 to 30,15.716493891544776 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.716493891544776 to 32,16.733037996533987 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.733037996533987 to 34,17.74999831405547 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.74999831405547 to 36,18.76695863157695 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.76695863157695 to 38,19.78391894909844 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.78391894909844 to 40,20.807214956289865 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.807214956289865 to 42,21.91777608976504 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.91777608976504 to 44,23.15782375215078 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.15782375215078 to 46,24.55736545690237 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.55736545690237 to 48,26.160725135465288 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.160725135465288 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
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
set object 36 rectangle from 24,15.716493891544799 to 30,18.82693389511865 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.82693389511865 to 32,19.863733449892482 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.863733449892482 to 34,20.900533004666315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.900533004666315 to 36,21.937332559440147 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.937332559440147 to 38,22.97413211421398 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.97413211421398 to 40,24.010931668987812 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.010931668987812 to 42,25.04773122376164 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.04773122376164 to 44,26.132084241247338 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.132084241247338 to 46,27.40712385592057 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.40712385592057 to 48,28.952039760231738 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.952039760231738 to 48.531,29.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 17 rectangle from 36,18.79908024839006 to 38,19.81149144675953 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.81149144675953 to 40,20.83062917882028 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.83062917882028 to 42,21.937302369542916 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.937302369542916 to 44,23.1726348179438 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.1726348179438 to 46,24.566280607575415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.566280607575415 to 48,26.161944592477266 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.161944592477266 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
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
set object 17 rectangle from 36,18.79908024839006 to 38,19.81149144675953 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.81149144675953 to 40,20.83062917882028 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.83062917882028 to 42,21.937302369542916 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.937302369542916 to 44,23.1726348179438 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.1726348179438 to 46,24.566280607575415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.566280607575415 to 48,26.161944592477266 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.161944592477266 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8167509992556163 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8167509992556163 to 6,3.816040127226685 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.816040127226685 to 8,4.815329255197753 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.815329255197753 to 10,5.814618383168821 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.814618383168821 to 12,6.81390751113989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.81390751113989 to 14,7.813196639110958 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.813196639110958 to 16,8.812485767082027 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.812485767082027 to 18,9.811774895053096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.811774895053096 to 20,10.811064023024164 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.811064023024164 to 22,11.810353150995233 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.810353150995233 to 24,12.809642278966301 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.809642278966301 to 30,15.807559457122839 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.807559457122839 to 32,16.81538125175164 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.81538125175164 to 34,17.823253646950047 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.823253646950047 to 36,18.83112604214846 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.83112604214846 to 38,19.838998437346866 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.838998437346866 to 40,20.85399707470998 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.85399707470998 to 42,21.956779308207853 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.956779308207853 to 44,23.187396960226195 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.187396960226195 to 46,24.575154321982957 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.575154321982957 to 48,26.163145462953285 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.163145462953285 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3 to 2,4.263659382807612 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.263659382807612 to 4,5.313105316841499 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.313105316841499 to 6,6.362551250875386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.362551250875386 to 8,7.411997184909273 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.411997184909273 to 10,8.46144311894316 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.46144311894316 to 12,9.510889052977047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.510889052977047 to 14,10.560334987010936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.560334987010936 to 16,11.609780921044823 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.609780921044823 to 18,12.65922685507871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.65922685507871 to 20,13.708672789112597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.708672789112597 to 22,14.758118723146485 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.758118723146485 to 24,15.807559457122853 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.807559457122853 to 30,18.93571894257091 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.93571894257091 to 32,19.97843705051673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.97843705051673 to 34,21.021155158462552 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.021155158462552 to 36,22.063873266408372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.063873266408372 to 38,23.106591374354192 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.106591374354192 to 40,24.149309482300012 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.149309482300012 to 42,25.192027590245836 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.192027590245836 to 44,26.28146820175405 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.28146820175405 to 46,27.562717910847336 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.562717910847336 to 48,29.116533769280906 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.116533769280906 to 48.531,29.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8167509992556163 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8167509992556163 to 6,3.816040127226685 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.816040127226685 to 8,4.815329255197753 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.815329255197753 to 10,5.814618383168821 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.814618383168821 to 12,6.81390751113989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.81390751113989 to 14,7.813196639110958 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.813196639110958 to 16,8.812485767082027 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.812485767082027 to 18,9.811774895053096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.811774895053096 to 20,10.811064023024164 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.811064023024164 to 22,11.810353150995233 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.810353150995233 to 24,12.809642278966301 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.809642278966301 to 30,15.807559457122839 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.807559457122839 to 32,16.81538125175164 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.81538125175164 to 34,17.823253646950047 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.823253646950047 to 36,18.83112604214846 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.83112604214846 to 38,19.838998437346866 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.838998437346866 to 40,20.85399707470998 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.85399707470998 to 42,21.956779308207853 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.956779308207853 to 44,23.187396960226195 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.187396960226195 to 46,24.575154321982957 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.575154321982957 to 48,26.163145462953285 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.163145462953285 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3 to 2,4.263659382807612 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.263659382807612 to 4,5.313105316841499 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.313105316841499 to 6,6.362551250875386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.362551250875386 to 8,7.411997184909273 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.411997184909273 to 10,8.46144311894316 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.46144311894316 to 12,9.510889052977047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.510889052977047 to 14,10.560334987010936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.560334987010936 to 16,11.609780921044823 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.609780921044823 to 18,12.65922685507871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.65922685507871 to 20,13.708672789112597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.708672789112597 to 22,14.758118723146485 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.758118723146485 to 24,15.807559457122853 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.807559457122853 to 30,18.93571894257091 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.93571894257091 to 32,19.97843705051673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.97843705051673 to 34,21.021155158462552 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.021155158462552 to 36,22.063873266408372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.063873266408372 to 38,23.106591374354192 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.106591374354192 to 40,24.149309482300012 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.149309482300012 to 42,25.192027590245836 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.192027590245836 to 44,26.28146820175405 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.28146820175405 to 46,27.562717910847336 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.562717910847336 to 48,29.116533769280906 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.116533769280906 to 48.531,29.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8183803122597086 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8183803122597086 to 6,3.821048146506254 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821048146506254 to 8,4.823715980752799 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.823715980752799 to 10,5.826383814999344 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.826383814999344 to 12,6.829051649245889 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.829051649245889 to 14,7.831719483492434 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.831719483492434 to 16,8.83438731773898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.83438731773898 to 18,9.837055151985526 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.837055151985526 to 20,10.839722986232069 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.839722986232069 to 22,11.842390820478613 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.842390820478613 to 24,12.845058654725158 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.845058654725158 to 30,15.853062469267169 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.853062469267169 to 32,16.856406257192834 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.856406257192834 to 34,17.85975035731601 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.85975035731601 to 36,18.863094457439193 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.863094457439193 to 38,19.86643855756237 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86643855756237 to 40,20.87731722277116 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.87731722277116 to 42,21.97620577014039 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97620577014039 to 44,23.202109379530686 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.202109379530686 to 46,24.583986179550838 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.583986179550838 to 48,26.164327679568586 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164327679568586 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.0833333333333335 to 2,4.3447563952183375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.3447563952183375 to 4,5.390966041249454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.390966041249454 to 6,6.437175687280571 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.437175687280571 to 8,7.483385333311688 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.483385333311688 to 10,8.529594979342805 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.529594979342805 to 12,9.575804625373921 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.575804625373921 to 14,10.622014271405037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.622014271405037 to 16,11.668223917436153 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.668223917436153 to 18,12.714433563467269 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.714433563467269 to 20,13.760643209498385 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.760643209498385 to 22,14.8068528555295 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.8068528555295 to 24,15.853062469267183 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.853062469267183 to 30,18.990098594345433 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.990098594345433 to 32,20.035777291946673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.035777291946673 to 34,21.081455989547916 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.081455989547916 to 36,22.127134687149155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.127134687149155 to 38,23.172813384750395 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.172813384750395 to 40,24.218492082351638 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.218492082351638 to 42,25.26417077995288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.26417077995288 to 44,26.356156750376126 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.356156750376126 to 46,27.640506772163988 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.640506772163988 to 48,29.198774112479438 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.198774112479438 to 48.531,29.809072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8183803122597086 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8183803122597086 to 6,3.821048146506254 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821048146506254 to 8,4.823715980752799 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.823715980752799 to 10,5.826383814999344 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.826383814999344 to 12,6.829051649245889 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.829051649245889 to 14,7.831719483492434 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.831719483492434 to 16,8.83438731773898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.83438731773898 to 18,9.837055151985526 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.837055151985526 to 20,10.839722986232069 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.839722986232069 to 22,11.842390820478613 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.842390820478613 to 24,12.845058654725158 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.845058654725158 to 30,15.853062469267169 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.853062469267169 to 32,16.856406257192834 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.856406257192834 to 34,17.85975035731601 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.85975035731601 to 36,18.863094457439193 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.863094457439193 to 38,19.86643855756237 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86643855756237 to 40,20.87731722277116 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.87731722277116 to 42,21.97620577014039 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97620577014039 to 44,23.202109379530686 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.202109379530686 to 46,24.583986179550838 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.583986179550838 to 48,26.164327679568586 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164327679568586 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.0833333333333335 to 2,4.3447563952183375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.3447563952183375 to 4,5.390966041249454 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.390966041249454 to 6,6.437175687280571 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.437175687280571 to 8,7.483385333311688 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.483385333311688 to 10,8.529594979342805 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.529594979342805 to 12,9.575804625373921 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.575804625373921 to 14,10.622014271405037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.622014271405037 to 16,11.668223917436153 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.668223917436153 to 18,12.714433563467269 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.714433563467269 to 20,13.760643209498385 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.760643209498385 to 22,14.8068528555295 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.8068528555295 to 24,15.853062469267183 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.853062469267183 to 30,18.990098594345433 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.990098594345433 to 32,20.035777291946673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.035777291946673 to 34,21.081455989547916 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.081455989547916 to 36,22.127134687149155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.127134687149155 to 38,23.172813384750395 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.172813384750395 to 40,24.218492082351638 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.218492082351638 to 42,25.26417077995288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.26417077995288 to 44,26.356156750376126 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.356156750376126 to 46,27.640506772163988 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.640506772163988 to 48,29.198774112479438 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.198774112479438 to 48.531,29.809072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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

