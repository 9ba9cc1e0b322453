#!/usr/bin/env python3
"""ctest radv_isa_parse: tools/radv_isa.py's reading of a RADV_DEBUG=shaders,shaderstats dump, on a small dump
written here in the layout Mesa 22.3's RADV prints (no driver needed): the split per pipeline and stage, the counts
by unit, transcendentals by kind, the kernel loop counted ITERATIONS / 4 times, occupancy from the VGPRs, the issue
cycles and the lobe's share."""
import pathlib
import sys
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
import radv_isa  # noqa: E402

DUMP = """\
radv: a start-up line before any marker, ignored
fcomb-isa: begin kernel/empty
shader: MESA_SHADER_COMPUTE
	vec1 32 ssa_1 = fexp2 ssa_0
After RA:
	 v1: %1:v[0] = v_exp_f32 %0:v[0]

Compute Shader
disasm:
BB0:
	v_add_f32_e32 v1, v1, v2                                    ; 06020501
	s_load_dwordx4 s[8:11], s[2:3], null                        ; f4080201 fa000000
	buffer_store_dword v1, v0, s[12:15], 0 offen glc            ; e0705000 80030100
	s_endpgm                                                    ; bf810000


Compute Shader:
*** SHADER STATS ***
SGPRs: 32
VGPRs: 12
Spilled SGPRs: 0
Spilled VGPRs: 0
Scratch size: 0
Latency: 100
Inverse Throughput: 20
********************
fcomb-isa: end kernel/empty
fcomb-isa: begin kernel/blinn_phong
Compute Shader
disasm:
BB0:
	s_mov_b32 s0, 0                                             ; be800380
BB1:
	v_log_f32_e32 v2, v1                                        ; 7e044f01
	v_mul_f32_e32 v2, s4, v2                                    ; 10040404
	v_exp_f32_e32 v2, v2                                        ; 7e044b02
	v_add_f32_e32 v1, v1, v2                                    ; 06020501
	s_add_i32 s0, s0, 1                                         ; 81008100
	s_cmp_lt_i32 s0, 16                                         ; bf049000
	s_cbranch_scc1 BB1                                          ; bf85fff9
BB2:
	v_mul_lo_u32 v3, v1, v1                                     ; d5690003 00020301
	s_endpgm                                                    ; bf810000

Compute Shader:
*** SHADER STATS ***
SGPRs: 32
VGPRs: 24
Scratch size: 0
********************
fcomb-isa: end kernel/blinn_phong
"""


class Parse(unittest.TestCase):
    def test_split_and_count(self):
        dumps = radv_isa.split_pipelines(DUMP)
        self.assertEqual(list(dumps), ["kernel/empty", "kernel/blinn_phong"])
        empty = radv_isa.shader_counts(dumps["kernel/empty"], "Compute Shader", "vega10", loop_trips=16)
        self.assertEqual((empty["valu"], empty["smem"], empty["vmem"], empty["control"], empty["salu"]),
                         (1, 1, 1, 1, 0))
        self.assertEqual((empty["vgprs"], empty["sgprs"], empty["scratch_bytes"]), (12, 32, 0))
        self.assertEqual((empty["aco_latency"], empty["aco_inverse_throughput"]), (100, 20))
        self.assertEqual(empty["trans_total"], 0)  # the ACO IR's v_exp_f32 above the disassembly is not counted
        self.assertEqual(empty["waves_per_simd"], 10)  # min(10, 256 // 12)

        pow_ = radv_isa.shader_counts(dumps["kernel/blinn_phong"], "Compute Shader", "vega10", loop_trips=16)
        # The loop body (4 VALU, 2 of them transcendental, 2 SALU, 1 branch) counts 16 times; the rest once.
        self.assertEqual(pow_["valu"], 4 * 16 + 1)
        self.assertEqual(pow_["valu_static"], 5)
        self.assertEqual(pow_["trans"], {"v_exp_f32": 16, "v_log_f32": 16})
        self.assertEqual(pow_["quarter_rate_int"], 1)
        self.assertEqual(pow_["salu"], 1 + 2 * 16)
        self.assertEqual(pow_["control"], 16 + 1)
        self.assertEqual(pow_["issue_cycles"], 65 + 3 * (32 + 1))
        self.assertEqual(pow_["waves_per_simd"], 10)  # min(10, 256 // 24)
        self.assertEqual(pow_["loops"], [{"valu": 4, "counted": 16}])

    def test_occupancy(self):
        self.assertEqual(radv_isa.occupancy(32, "vega10"), 8)
        self.assertEqual(radv_isa.occupancy(48, "navi21"), 10)  # 512 // 48
        self.assertEqual(radv_isa.occupancy(16, "navi21"), 16)  # the wave limit
        self.assertEqual(radv_isa.occupancy(48, "navi21", wave_size=32), 21)  # 1024 // 48

    def test_two_loops_in_a_kernel_are_refused(self):
        lines = ["BB0:", "\tv_mov_b32 v0, 0", "\ts_cbranch_scc1 BB0", "BB1:", "\tv_mov_b32 v1, 0", "\ts_branch BB1"]
        with self.assertRaises(radv_isa.Refused):
            radv_isa.count_instructions(lines, loop_trips=16)
        self.assertEqual(radv_isa.count_instructions(lines)["valu"], 2)  # fragment: each loop once (per light)

    def test_lobe_share(self):
        def p(valu, trans):
            return {"valu": valu, "salu": 0, "trans_total": sum(trans.values()), "trans": trans,
                    "issue_cycles": valu + 3 * sum(trans.values()), "quarter_rate_int": 0}
        run = {"iterations": 64, "pipelines": {
            "kernel/empty": p(131, {}),
            "kernel/blinn_phong": p(131 + 64 * 8, {"v_exp_f32": 64, "v_log_f32": 64}),
            "kernel/f_kv": p(131 + 64 * 7, {}),
            "fragment/paper/empty": p(100, {}),
            "fragment/paper/blinn_phong": p(120, {"v_exp_f32": 1, "v_log_f32": 1}),
        }}
        radv_isa.lobe_shares(run)
        pow_lobe = run["pipelines"]["kernel/blinn_phong"]["lobe"]
        self.assertEqual((pow_lobe["valu"], pow_lobe["issue_cycles"], pow_lobe["ratio_to_pow"]), (8, 14, 1))
        self.assertEqual(pow_lobe["trans"], {"v_exp_f32": 1, "v_log_f32": 1})
        self.assertAlmostEqual(run["pipelines"]["kernel/f_kv"]["lobe"]["ratio_to_pow"], 0.5)
        self.assertEqual(run["pipelines"]["fragment/paper/blinn_phong"]["lobe"]["issue_cycles"], 26)

    def test_compare(self):
        ref = {"mesa": "Mesa 1", "family": "navi21", "pipelines": {"kernel/f_kv": {"valu": 100, "vgprs": 16}}}
        same = {"mesa": "Mesa 1", "family": "navi21", "pipelines": {"kernel/f_kv": {"valu": 109, "vgprs": 16}}}
        moved = {"mesa": "Mesa 1", "family": "navi21", "pipelines": {"kernel/f_kv": {"valu": 111, "vgprs": 16}}}
        other = {"mesa": "Mesa 2", "family": "navi21", "pipelines": {"kernel/f_kv": {"valu": 500}}}
        self.assertEqual(radv_isa.moved(same, [ref]), (True, []))
        self.assertEqual(len(radv_isa.moved(moved, [ref])[1]), 1)
        self.assertEqual(radv_isa.moved(other, [ref]), (False, []))  # another Mesa: not compared


if __name__ == "__main__":
    unittest.main()
